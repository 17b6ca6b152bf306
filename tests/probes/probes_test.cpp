// The height gauge and the face sensor (run/probes.hpp) on still water, where
// the answer is known: the level of the water and the hydrostatic pressure.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "errors.hpp"
#include "fluid/fluid_fields.hpp"
#include "run/probes.hpp"
#include "simulation/simulation.hpp"
#include "support/scene_files.hpp"

namespace {

using swell::Probes;
using swell_test::load;

// The hydrostatic tank: water 0.2 m deep on y = 0 in a tank 0.5 m wide,
// spacing 0.01, compressed hydrostatically from its surface at y = 0.2 (its
// points stay on the lattice, their densities follow the depth).
constexpr double depth = 0.2, spacing = 0.01, rho0 = 1000, g = 9.81;

void shift_fluid_up(swell::Simulation& s, double by) {
    auto& particles = s.particles();
    double* y = particles.vector(swell::field::position).c[1];
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (particles.kind()[i] == swell::Kind::Fluid)
            y[i] += by;
}

}  // namespace

// A gauge on the floor of still water reads the water's level: the top row
// of points lies half a spacing below the surface, y = 0.195, and the kernel
// sum crosses 0.5 half a spacing above it, to the lattice's rounding (a
// hundredth of a spacing; measured 2.4e-5 m on 2026-12-22). A line wholly
// above the water reads 0, one wholly under it its length.
TEST(HeightGauge, ReadsTheLevelOfStillWater) {
    auto scene = load("scenes/hydrostatic/hydrostatic_2d.json");
    swell::Simulation s(scene);
    for (double x : {0.105, 0.25, 0.395}) {
        const Probes::HeightGauge gauge{{x, 0, 0}, 1, 0.3};
        EXPECT_NEAR(Probes::water_height(s, gauge), depth, 0.01 * spacing) << x;
    }
    EXPECT_EQ(Probes::water_height(s, {{0.25, 0.25, 0}, 1, 0.05}), 0.0);
    EXPECT_EQ(Probes::water_height(s, {{0.25, 0.02, 0}, 1, 0.1}), 0.1);
}

// The reading follows the surface continuously: the water lifted by a tenth
// of a spacing at a time reads a tenth of a spacing higher each time (the
// volume gauge of /probes/surface, counting points in a box, moves only when
// a row of points crosses the box's top). The lattice leaves a ripple of about
// a hundredth of a spacing (measured 1.3e-4 dx at most); twice that is allowed.
TEST(HeightGauge, MovesSmoothlyWithTheSurface) {
    auto scene = load("scenes/hydrostatic/hydrostatic_2d.json");
    swell::Simulation s(scene);
    const Probes::HeightGauge gauge{{0.25, 0.1, 0}, 1, 0.2};  // its foot under water
    const double start = Probes::water_height(s, gauge);
    for (int k = 1; k <= 10; ++k) {
        shift_fluid_up(s, 0.1 * spacing);
        const double read = Probes::water_height(s, gauge) - start;
        EXPECT_NEAR(read, 0.1 * spacing * k, 0.02 * spacing) << "lifted by " << k << " tenths";
    }
}

// A sensor on a side wall's face, its normal into the water, reads the
// hydrostatic pressure at its depth (the tank is compressed hydrostatically at
// t = 0, and the points it sees lie symmetrically about its depth: measured
// within 0.01 Pa); above the water it reads 0, as a dry transducer.
TEST(FaceSensor, ReadsTheHydrostaticPressureOnAWall) {
    auto scene = load("scenes/hydrostatic/hydrostatic_2d.json");
    swell::Simulation s(scene);
    for (double y : {0.02, 0.1, 0.18}) {
        const Probes::FaceSensor left{{0, y, 0}, {1, 0, 0}, 0.25};
        const Probes::FaceSensor right{{0.5, y, 0}, {-1, 0, 0}, 0.25};
        const double expected = rho0 * g * (depth - y);
        EXPECT_NEAR(Probes::pressure_on_face(s, left), expected, 1.0) << y;
        EXPECT_NEAR(Probes::pressure_on_face(s, right), expected, 1.0) << y;
    }
    EXPECT_EQ(Probes::pressure_on_face(s, {{0, 0.3, 0}, {1, 0, 0}, 0.25}), 0.0);
}

// A sensor sees only the fluid on its side of its face. On a face laid
// through the water at y = 0.1, the sensor facing up averages the water above
// it, whose pressure is lower, the one facing down the water below; the
// probe without a normal averages both (measured: 928.7, 1033.3 and 981.0 Pa
// against rho0 g (H - y) = 981 Pa). Each side differs from the whole by the
// depth of its half-support's centroid, about half a spacing here.
TEST(FaceSensor, SeesOnlyTheFluidOnItsSide) {
    auto scene = load("scenes/hydrostatic/hydrostatic_2d.json");
    swell::Simulation s(scene);
    const Probes::FaceSensor up{{0.25, 0.1, 0}, {0, 1, 0}, 0.25};
    const Probes::FaceSensor down{{0.25, 0.1, 0}, {0, -1, 0}, 0.25};
    const double both = Probes::pressure_at(s, {0.25, 0.1, 0});
    const double above = Probes::pressure_on_face(s, up), below = Probes::pressure_on_face(s, down);
    EXPECT_NEAR(both, rho0 * g * (depth - 0.1), 1.0);
    EXPECT_NEAR(both - above, rho0 * g * 0.5 * spacing, 0.3 * rho0 * g * 0.5 * spacing);
    EXPECT_NEAR(below - both, rho0 * g * 0.5 * spacing, 0.3 * rho0 * g * 0.5 * spacing);
}

// A drop above the water, with air under it, is not the water's height: a
// blob of the tank's water moved over the gauge, 0.1 m above the surface,
// leaves the reading at the level of the water around it (the blob taken from
// a corner far from the gauge).
TEST(HeightGauge, ReadsTheWaterNotADropAboveIt) {
    auto scene = load("scenes/hydrostatic/hydrostatic_2d.json");
    swell::Simulation s(scene);
    auto& particles = s.particles();
    auto x = particles.vector(swell::field::position);
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (particles.kind()[i] == swell::Kind::Fluid && x.c[0][i] > 0.45 && x.c[1][i] < 0.05) {
            x.c[0][i] -= 0.2;  // from x in [0.45, 0.5] to [0.25, 0.3]
            x.c[1][i] += 0.3;  // from y in [0, 0.05] to [0.3, 0.35]
        }
    const Probes::HeightGauge gauge{{0.275, 0, 0}, 1, 0.4};
    EXPECT_NEAR(Probes::water_height(s, gauge), depth, 0.01 * spacing);
}

// Placed where it cannot measure, a probe is refused with its place: a face
// sensor whose normal points into the wall, a zero normal, a gauge whose foot
// lies inside the floor.
TEST(Probes, RefusesAProbeThatCannotMeasure) {
    auto refused = [](const std::string& set, const std::string& expected) {
        auto scene = load("scenes/hydrostatic/hydrostatic_2d.json", {set});
        swell::Simulation s(scene);
        try {
            Probes::check(scene.resolved["probes"], s, scene.source);
            ADD_FAILURE() << set << ": not refused";
        } catch (const swell::InputError& e) {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
        }
    };
    refused("/probes/pressure=[{\"point\": [0, 0.1], \"normal\": [-1, 0]}]",
            "/probes/pressure/0/normal: expected the sensor's side of the face to hold fluid");
    refused("/probes/pressure=[{\"point\": [0, 0.1], \"normal\": [0, 0]}]",
            "/probes/pressure/0/normal: expected a normal pointing from the face into the fluid, "
            "found the zero vector");
    refused("/probes/height=[{\"foot\": [0.25, -0.03], \"length\": 0.3}]",
            "/probes/height/0/foot: expected the gauge's foot on or above the floor");
    // The same probes placed right are accepted.
    auto scene = load("scenes/hydrostatic/hydrostatic_2d.json",
                      {"/probes/pressure=[{\"point\": [0, 0.1], \"normal\": [1, 0]}]",
                       "/probes/height=[{\"foot\": [0.25, 0], \"length\": 0.3}]"});
    swell::Simulation s(scene);
    EXPECT_NO_THROW(Probes::check(scene.resolved["probes"], s, scene.source));
}

// Walls by continuity hold the fluid off their face (by about h); a sensor on
// such a wall reads the wall's own pressure, which is what holds the fluid.
// The hydrostatic tank as SPHERIC Test 2 runs (Wendland C2 at h = sqrt(3) dx,
// Fourtakas diffusion, alpha = 0.01), after 0.3 s: the side walls' sensors
// read what the water reads two smoothing lengths from the wall at the same
// depth within 2.5% of the deepest pressure (measured on 2026-12-22: within
// 0.3% between, 1.7% high 0.01 m over the floor, where the sensor's first
// layer meets the floor's corner, 1.3% low 0.02 m under the surface, where
// the wall points' support is cut by it), and the hydrostatic pressure within
// 5% (the tank still settles from its start at 0.3 s). Without diffusion and with the cubic
// spline at h = dx, the same walls' pressures scatter by 20% about the
// hydrostatic line.
TEST(FaceSensor, ReadsTheWallsOwnPressureOnWallsByContinuity) {
    const double ratio = std::sqrt(3.0), h = ratio * spacing;
    auto scene =
        load("scenes/hydrostatic/hydrostatic_2d.json",
             {"/time/end=0.3", "/time/step=0.0001", "/fluid/kernel={\"type\":\"wendland_c2\"}",
              "/fluid/smoothing_ratio=1.7320508075688772", "/fluid/density_diffusion=fourtakas",
              "/fluid/artificial_viscosity=0.01"});
    swell::Simulation s(scene);
    while (!s.finished())
        s.step();
    for (double y : {0.01, 0.06, 0.1, 0.14, 0.18}) {
        const Probes::FaceSensor left{{0, y, 0}, {1, 0, 0}, 0.25};
        const Probes::FaceSensor right{{0.5, y, 0}, {-1, 0, 0}, 0.25};
        const double water_left = Probes::pressure_at(s, {2 * h, y, 0});
        const double water_right = Probes::pressure_at(s, {0.5 - 2 * h, y, 0});
        EXPECT_NEAR(Probes::pressure_on_face(s, left), water_left, 0.025 * rho0 * g * depth) << y;
        EXPECT_NEAR(Probes::pressure_on_face(s, right), water_right, 0.025 * rho0 * g * depth) << y;
        EXPECT_NEAR(Probes::pressure_on_face(s, left), rho0 * g * (depth - y),
                    0.05 * rho0 * g * depth)
            << y;
    }
}
