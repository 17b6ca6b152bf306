// Rigid bodies coupled to the fluid: Archimedes, and action against reaction.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "fluid/fluid_fields.hpp"
#include "scene/scene_loader.hpp"
#include "simulation/simulation.hpp"
#include "support/scene_files.hpp"

namespace {

using swell_test::load;

Eigen::Vector3d total_momentum(const swell::Simulation& s) {
    const auto& p = s.particles();
    const auto u = p.vector(swell::field::velocity_half);
    const double* m = p.scalar(swell::field::mass);
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind()[i] == swell::Kind::Fluid)
            for (int d = 0; d < p.dimension(); ++d)
                total[d] += m[i] * u.c[d][i];
    for (const auto& b : s.bodies())
        total += b.state.mass * b.state.velocity_half;
    return total;
}

}  // namespace

// A box of density ratio 0.5 or 0.3 dropped on still water settles at the
// Archimedes draft: with the water level raised by the displaced area, its
// centre of mass rests at level - draft + height/2. Asserted within half a
// point spacing (the scene's 0.02 m) for the mean over the last second of
// three, with the heave amplitude of the last second below that of the first.
// The third case has h = 1.3 dx: the force's volume correction takes the
// point's volume dx^n, not h^n (which would lift the box by 1.69 times its
// weight's worth of buoyancy; docs/method.md, 5.2).
class FloatingBox : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(FloatingBox, SettlesAtTheArchimedesDraft) {
    const auto [ratio, smoothing_ratio] = GetParam();
    const double rho0 = 1000, width = 0.2, height = 0.1, tank = 1.0, depth = 0.3;
    auto scene = load("scenes/floating_box/floating_box_2d.json",
                      {"/bodies/0/density=" + std::to_string(ratio * rho0), "/output/vtk=false",
                       "/fluid/smoothing_ratio=" + std::to_string(smoothing_ratio)});
    swell::Simulation simulation(scene);
    std::vector<std::pair<double, double>> heave;  // (t, y of the centre of mass)
    while (!simulation.finished()) {
        simulation.step();
        heave.emplace_back(simulation.time(), simulation.bodies()[0].state.position[1]);
    }
    const double draft = ratio * height;
    const double level = depth + width * draft / tank;
    const double expected = level - draft + height / 2;
    double late_sum = 0, late_n = 0, early_min = 1e9, early_max = -1e9, late_min = 1e9,
           late_max = -1e9;
    for (const auto& [t, y] : heave) {
        if (t >= 2.0) {
            late_sum += y;
            late_n += 1;
            late_min = std::min(late_min, y);
            late_max = std::max(late_max, y);
        } else if (t >= 0.3 && t < 1.3) {
            early_min = std::min(early_min, y);
            early_max = std::max(early_max, y);
        }
    }
    const double mean = late_sum / late_n;
    std::printf(
        "density ratio %.1f, h/dx %.1f: centre of mass %.4f m over the last second (Archimedes "
        "%.4f m, draft "
        "%.4f found vs %.4f), heave amplitude %.4f m early, %.4f m late\n",
        ratio, smoothing_ratio, mean, expected, level - (mean - height / 2), draft,
        (early_max - early_min) / 2, (late_max - late_min) / 2);
    EXPECT_NEAR(mean, expected, 0.5 * scene.resolved["fluid"]["spacing"].get<double>());
    EXPECT_LT(late_max - late_min, early_max - early_min);
    EXPECT_EQ(simulation.wall_crossings().total_crossed(), 0);
}

INSTANTIATE_TEST_SUITE_P(DensityRatios, FloatingBox,
                         ::testing::Values(std::pair{0.5, 1.0}, std::pair{0.3, 1.0},
                                           std::pair{0.5, 1.3}));

// With c_V = 1 the force on a rigid point from a fluid point is equal and
// opposite to the fluid point's force from it, so fluid plus body momentum is
// conserved to rounding in a periodic box without gravity.
TEST(RigidCoupling, MomentumConservedWithoutVolumeCorrection) {
    auto scene = load("tests/scenes/periodic_body_2d.json");
    swell::Simulation simulation(scene);
    simulation.step();  // the first step sets the half-step velocities
    const Eigen::Vector3d start = total_momentum(simulation);
    double worst = 0;
    while (!simulation.finished()) {
        simulation.step();
        worst = std::max(worst, (total_momentum(simulation) - start).norm());
    }
    const double scale = simulation.total_mass() * 0.4;
    std::printf("largest momentum change %.3g kg m/s against a scale of %.3g\n", worst, scale);
    EXPECT_GT((simulation.bodies()[0].state.velocity - Eigen::Vector3d(0.1, -0.2, 0)).norm(),
              1e-3);  // it was pushed
    EXPECT_LT(worst, 1e-11 * scale);
}

// A partly held body (/bodies/N/hold_free) moves only along what is free: the
// box dropped onto the water with only y free keeps its x and its orientation
// exactly while it falls and floats, and is fully free after hold_until.
TEST(PartlyHeldBody, MovesOnlyAlongItsFreeDirections) {
    auto scene = load("scenes/floating_box/floating_box_2d.json",
                      {"/bodies/0/hold_until=0.4", "/bodies/0/hold_free=[\"y\"]",
                       "/bodies/0/boxes=[{\"min\": [0.3, 0.32], \"max\": [0.5, 0.42]}]",
                       "/time/end=0.6", "/output/vtk=false"});
    swell::Simulation simulation(scene);
    const Eigen::Vector3d start = simulation.bodies()[0].state.position;
    bool turned_after_release = false;
    while (!simulation.finished()) {
        simulation.step();
        const auto& b = simulation.bodies()[0];
        if (simulation.time() < 0.4 - 1e-9) {
            ASSERT_EQ(b.state.position[0], start[0]) << "t = " << simulation.time();
            ASSERT_EQ(b.state.orientation, Eigen::Matrix3d::Identity())
                << "t = " << simulation.time();
        } else if (b.state.orientation != Eigen::Matrix3d::Identity() ||
                   b.state.position[0] != start[0]) {
            turned_after_release = true;
        }
    }
    // It fell onto the water (0.02 above it at the start) and was caught.
    EXPECT_LT(simulation.bodies()[0].state.position[1], start[1] - 0.01);
    EXPECT_TRUE(turned_after_release);  // off centre in the tank: the waves move it once free
}

// A locked body (/bodies/N/locked) stays held along what is locked after the
// release too: the same off-centre box, released at t = 0.1 with x and its
// rotation locked, falls onto the water and is caught, but keeps its x and
// its orientation exactly, where the free box above was moved and turned.
TEST(LockedBody, StaysHeldAlongWhatIsLockedAfterTheRelease) {
    auto scene = load("scenes/floating_box/floating_box_2d.json",
                      {"/bodies/0/hold_until=0.1", "/bodies/0/locked=[\"x\", \"rz\"]",
                       "/bodies/0/boxes=[{\"min\": [0.3, 0.32], \"max\": [0.5, 0.42]}]",
                       "/time/end=0.4", "/output/vtk=false"});
    swell::Simulation simulation(scene);
    const Eigen::Vector3d start = simulation.bodies()[0].state.position;
    while (!simulation.finished()) {
        simulation.step();
        const auto& b = simulation.bodies()[0];
        ASSERT_EQ(b.state.position[0], start[0]) << "t = " << simulation.time();
        ASSERT_EQ(b.state.orientation, Eigen::Matrix3d::Identity()) << "t = " << simulation.time();
    }
    EXPECT_LT(simulation.bodies()[0].state.position[1], start[1] - 0.01);
}
