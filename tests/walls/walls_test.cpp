// Walls that hold: the leaks are counted, the extrapolated walls
// have none where the paper's rest-density walls leak, bodies stop on walls
// and stop the run when they leave the domain, and a body floats the same
// wherever a periodic seam falls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "errors.hpp"
#include "fluid/fluid_fields.hpp"
#include "geometry/tank.hpp"
#include "simulation/simulation.hpp"
#include "support/scene_files.hpp"
#include "walls/extrapolated_wall_pressure.hpp"
#include "walls/wall_crossings.hpp"

namespace {

using swell_test::load;
using V = Eigen::Vector3d;

void run_to_end(swell::Simulation& s) {
    while (!s.finished())
        s.step();
}

}  // namespace

namespace {
bool enters(const V& p0, const V& p1, const V& lo, const V& hi, int dim) {
    return swell::path_entry(p0, p1, lo, hi, dim).has_value();
}
}  // namespace

TEST(PathEntry, FindsEntriesAndPassagesNotStaysOrMisses) {
    const V lo(0, 0, 0), hi(1, 1, 0);
    // Into the box through its top face.
    EXPECT_TRUE(enters(V(0.5, 1.1, 0), V(0.5, 0.9, 0), lo, hi, 2));
    // Through it within one step (a thin wall, a fast point).
    EXPECT_TRUE(enters(V(0.5, 1.5, 0), V(0.5, -0.5, 0), lo, hi, 2));
    // Already inside: counted when it entered, not again.
    EXPECT_FALSE(enters(V(0.5, 0.9, 0), V(0.5, 0.8, 0), lo, hi, 2));
    // Onto the face only (the open box is the wall's inside), and out again.
    EXPECT_FALSE(enters(V(0.5, 1.1, 0), V(0.5, 1.0, 0), lo, hi, 2));
    EXPECT_FALSE(enters(V(0.5, 0.9, 0), V(0.5, 1.1, 0), lo, hi, 2));
    // Past a corner without touching it, and along a face outside it.
    EXPECT_FALSE(enters(V(1.5, 0.8, 0), V(0.8, 1.5, 0), lo, hi, 2));
    EXPECT_FALSE(enters(V(-0.5, 1.0, 0), V(1.5, 1.0, 0), lo, hi, 2));
    // Diagonally in across a corner.
    EXPECT_TRUE(enters(V(1.1, 1.1, 0), V(0.9, 0.9, 0), lo, hi, 2));
    // 3D: beside the box in z, then into it.
    EXPECT_FALSE(enters(V(0.5, 1.1, 2), V(0.5, 0.9, 2), V(0, 0, 0), V(1, 1, 1), 3));
    EXPECT_TRUE(enters(V(0.5, 1.1, 0.5), V(0.5, 0.9, 0.5), V(0, 0, 0), V(1, 1, 1), 3));
    // Where: a quarter of the way, through the top face; from a face itself, at once.
    const auto e = swell::path_entry(V(0.2, 1.1, 0), V(0.6, 0.7, 0), lo, hi, 2);
    ASSERT_TRUE(e);
    EXPECT_NEAR(e->t, 0.25, 1e-12);
    EXPECT_EQ(e->axis, 1);
    EXPECT_EQ(e->face, 1.0);
    const auto f = swell::path_entry(V(1.0, 0.5, 0), V(0.9, 0.5, 0), lo, hi, 2);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->t, 0.0);
    EXPECT_EQ(f->axis, 0);
}

namespace {
// A 2D domain with these walls, and n fluid points with the fields a drift moves.
swell::Domain domain_with_walls(const V& max, const std::vector<swell::WallRegion>& walls) {
    swell::Domain domain;
    domain.dimension = 2;
    domain.min = V(0, -1, 0);
    domain.max = max;
    domain.walls = walls;
    return domain;
}

swell::ParticleStore drifting_points(std::size_t n) {
    swell::ParticleStore p(2);
    p.declare_vector(swell::field::position);
    p.declare_vector(swell::field::velocity);
    p.declare_vector(swell::field::velocity_half);
    p.add_points(n, swell::Kind::Fluid);
    return p;
}
}  // namespace

// A point held back keeps its height above the wall from before the step,
// slides along it, and loses its velocity into it; pushed down again and
// again it stays where it was. Put on the face itself instead, it would sit
// half a spacing from the wall's first row and be caught at every step: the
// sheet of such points that blew up the quick steady wave (docs/decisions.md).
TEST(WallCrossings, AHeldBackPointKeepsItsHeightAndSlidesAlongTheWall) {
    const swell::Domain domain =
        domain_with_walls(V(2, 1, 0), {{"floor", V(0, -1, 0), V(2, 0, 0)}});
    swell::ParticleStore p = drifting_points(2);
    const double dt = 0.01;
    // Point 0: 4 mm above the floor, moving down 1 m/s and along it 0.5 m/s,
    // drifted 10 mm down to 6 mm inside. Point 1: well above, untouched.
    p.set_vector_at(swell::field::velocity_half, 0, V(0.5, -1, 0));
    p.set_vector_at(swell::field::velocity, 0, V(0.5, -1, 0));
    p.set_vector_at(swell::field::position, 0, V(1.0 + 0.5 * dt, 0.004 - dt, 0));
    p.set_vector_at(swell::field::velocity_half, 1, V(0, -1, 0));
    p.set_vector_at(swell::field::position, 1, V(1.0, 0.5 - dt, 0));
    swell::WallCrossings walls(domain, true);
    walls.count(p, domain, dt);
    V x = p.vector_at(swell::field::position, 0);
    EXPECT_NEAR(x[1], 0.004, 1e-15);  // its height before the step, not the face (0)
    EXPECT_NEAR(x[0], 1.005, 1e-15);  // the whole step along the wall
    EXPECT_EQ(p.vector_at(swell::field::velocity_half, 0)[1], 0.0);
    EXPECT_EQ(p.vector_at(swell::field::velocity, 0)[1], 0.0);
    EXPECT_EQ(p.vector_at(swell::field::velocity, 0)[0], 0.5);
    EXPECT_NEAR(p.vector_at(swell::field::position, 1)[1], 0.49, 1e-15);
    EXPECT_EQ(walls.total_held_back(), 1);
    EXPECT_EQ(walls.total_crossed(), 0);
    // Pushed down again: by less than its height it moves down; by more, it
    // stays where it was (the face is never where it ends up).
    for (const double down : {0.003, 0.02}) {
        p.set_vector_at(swell::field::velocity_half, 0, V(0, -down / dt, 0));
        p.set_vector_at(swell::field::position, 0, V(1.005, 0.004 - down, 0));
        walls.count(p, domain, dt);
        x = p.vector_at(swell::field::position, 0);
        EXPECT_NEAR(x[1], down < 0.004 ? 0.004 - down : 0.004, 1e-15) << "down " << down;
    }
    EXPECT_EQ(walls.total_held_back(), 2);
}

// At a corner: a point held back by the floor, sliding along it, would end
// inside a side wall checked before the floor; it stays where it was instead.
TEST(WallCrossings, AHeldBackPointDoesNotSlideIntoAnotherWall) {
    const swell::Domain domain = domain_with_walls(
        V(3, 1, 0), {{"side", V(1.9, 0, 0), V(2, 1, 0)}, {"floor", V(0, -1, 0), V(2, 0, 0)}});
    swell::ParticleStore p = drifting_points(1);
    const double dt = 0.01;
    // From (1.85, 0.004) at (10, -1) m/s to (1.95, -0.006): into the floor,
    // past the side wall's foot without entering it.
    p.set_vector_at(swell::field::velocity_half, 0, V(10, -1, 0));
    p.set_vector_at(swell::field::velocity, 0, V(10, -1, 0));
    p.set_vector_at(swell::field::position, 0, V(1.95, -0.006, 0));
    swell::WallCrossings walls(domain, true);
    walls.count(p, domain, dt);
    const V x = p.vector_at(swell::field::position, 0);
    EXPECT_NEAR(x[0], 1.85, 1e-12);  // not 1.95, inside the side wall
    EXPECT_NEAR(x[1], 0.004, 1e-12);
    EXPECT_EQ(walls.total_held_back(), 1);
}

// The boxes a tank declares hold each of its wall points exactly once and
// none of the fluid's lattice, open or closed, in 2D and 3D.
TEST(TankWallRegions, HoldEveryWallPointOnceAndNoFluid) {
    for (const int dim : {2, 3})
        for (const bool open_top : {true, false}) {
            const V lo(0, 0, 0), hi(0.2, 0.1, dim == 3 ? 0.14 : 0.0);
            const double dx = 0.02;
            const auto walls = swell::tank_walls(lo, hi, dx, 2, open_top, dim);
            const auto regions = swell::tank_wall_regions(lo, hi, dx, 2, open_top, dim, "tank_0");
            auto inside = [&](const V& p) {
                int n = 0;
                for (const auto& r : regions) {
                    bool in = true;
                    for (int d = 0; d < dim; ++d)
                        in = in && p[d] > r.min[d] && p[d] < r.max[d];
                    n += in ? 1 : 0;
                }
                return n;
            };
            for (const V& p : walls)
                ASSERT_EQ(inside(p), 1)
                    << dim << "D, open " << open_top << ": wall point " << p.transpose();
            const int nz = dim == 3 ? 7 : 1;
            for (int i = 0; i < 10; ++i)
                for (int j = 0; j < 5; ++j)
                    for (int k = 0; k < nz; ++k) {
                        const V p((i + 0.5) * dx, (j + 0.5) * dx, dim == 3 ? (k + 0.5) * dx : 0.0);
                        ASSERT_EQ(inside(p), 0) << "fluid point " << p.transpose();
                    }
        }
}

// The equation of state sampled for the walls' density and diffusion's
// hydrostatic gradient: its inverse and its slope c^2 (Tait: c0^2 (rho/rho0)^6).
TEST(EquationOfStateTable, InvertsTheEquationOfStateAndGivesItsSlope) {
    auto scene =
        load("scenes/hydrostatic/hydrostatic_2d.json", {"/fluid/wall_density=\"extrapolated\""});
    swell::Simulation s(scene);
    const swell::EquationOfStateTable& eos = s.fluid()->eos_table;
    for (const double rho : {1000.0, 1000.5, 1012.0, 1100.0, 1400.0}) {
        double p = 0;
        s.fluid()->eos->pressure(&rho, &p, 1);
        EXPECT_NEAR(eos.density_for(p), rho, 1e-6 * rho) << "rho " << rho;
        EXPECT_NEAR(eos.slope_at(rho), 400 * std::pow(rho / 1000, 6), 1e-3 * 400) << "rho " << rho;
    }
}

// Water at rest in a tank: the extrapolated walls carry the hydrostatic
// pressure of their depth, rho0 g (H - y) (the floor's first layer at
// y = -dx/2 has 0.205 m of water over it). The second layer lies at the
// support's edge from the nearest fluid: no fluid point sees it, and it
// keeps p = 0.
TEST(ExtrapolatedWallPressure, FloorCarriesTheHydrostaticPressure) {
    auto scene = load("scenes/hydrostatic/hydrostatic_2d.json",
                      {"/time/end=0.01", "/fluid/wall_density=\"extrapolated\""});
    swell::Simulation s(scene);
    run_to_end(s);
    const auto& p = s.particles();
    const double* pressure = p.scalar(swell::field::pressure);
    int checked = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const V x = p.vector_at(swell::field::position, i);
        if (p.kind()[i] != swell::Kind::Wall || x[0] < 0.1 || x[0] > 0.4 || x[1] > 0)
            continue;
        if (x[1] < -0.01) {
            EXPECT_EQ(pressure[i], 0.0) << "wall point at " << x.transpose();
            continue;
        }
        const double expected = 1000 * 9.81 * (0.2 - x[1]);
        EXPECT_NEAR(pressure[i], expected, 0.01 * expected) << "wall point at " << x.transpose();
        ++checked;
    }
    EXPECT_EQ(checked, 30);  // x in (0.1, 0.4) at spacing 0.01
}

// Gravity turned upwards: the water pulls away from the floor, whose
// extrapolated pressure p_f + rho_f g.(x_w - x_f) is then below 0. Kept at 0
// by default (a wall that never pulls); with /fluid/wall_tension the floor
// takes it, about -rho0 |g| (y_f - y_w) over its fluid neighbours.
TEST(ExtrapolatedWallPressure, AFloorTakesTensionOnlyWhenTheSceneAllowsIt) {
    for (const bool tension : {false, true}) {
        auto scene = load("scenes/hydrostatic/hydrostatic_2d.json",
                          {"/fluid/wall_density=\"extrapolated\"", "/gravity=[0,9.81]",
                           "/fluid/wall_tension=" + std::string(tension ? "true" : "false")});
        swell::Simulation s(scene);
        s.step();
        const auto& p = s.particles();
        const double* pressure = p.scalar(swell::field::pressure);
        int checked = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const V x = p.vector_at(swell::field::position, i);
            if (p.kind()[i] != swell::Kind::Wall || x[0] < 0.1 || x[0] > 0.4 || x[1] > 0 ||
                x[1] < -0.01)
                continue;
            if (tension) {
                EXPECT_LT(pressure[i], -50.0) << "wall point at " << x.transpose();
                EXPECT_GT(pressure[i], -300.0) << "wall point at " << x.transpose();
            } else {
                EXPECT_EQ(pressure[i], 0.0) << "wall point at " << x.transpose();
            }
            ++checked;
        }
        EXPECT_EQ(checked, 30);
    }
}

// The 2D dam break's surge hits the far wall at 2.6 m/s: the paper's
// rest-density walls let fluid into the tank's walls, the dynamic and the
// extrapolated ones do not.
TEST(WallCrossings, RestWallsLeakDynamicAndExtrapolatedWallsHold) {
    auto leaky = load("scenes/dam_break/dam_break_2d.json",
                      {"/fluid/wall_density=\"rest\"", "/fluid/no_penetration=false"});
    swell::Simulation rest(leaky);
    run_to_end(rest);
    EXPECT_GT(rest.wall_crossings().total_crossed(), 5);
    ASSERT_EQ(rest.wall_crossings().names(), std::vector<std::string>{"tank_0"});

    // The pressure alone holds, by continuity or extrapolated: no_penetration
    // is off, and would not have been needed.
    for (const std::string walls : {"continuity", "extrapolated"}) {
        auto holding =
            load("scenes/dam_break/dam_break_2d.json",
                 {"/fluid/wall_density=\"" + walls + "\"", "/fluid/no_penetration=false"});
        swell::Simulation s(holding);
        run_to_end(s);
        EXPECT_EQ(s.wall_crossings().total_crossed(), 0) << walls;
    }
}

// no_penetration holds back what the leaky walls let through: no fluid point
// ends a step inside the walls, and every one it stopped is counted.
TEST(WallCrossings, NoPenetrationHoldsBackWhatRestWallsLetThrough) {
    auto scene = load("scenes/dam_break/dam_break_2d.json", {"/fluid/wall_density=\"rest\""});
    swell::Simulation s(scene);
    const std::vector<swell::WallRegion> walls = s.domain().walls;
    ASSERT_FALSE(walls.empty());
    while (!s.finished()) {
        s.step();
        const auto& p = s.particles();
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.kind()[i] != swell::Kind::Fluid)
                continue;
            const V x = p.vector_at(swell::field::position, i);
            for (const auto& w : walls)
                ASSERT_FALSE(x[0] > w.min[0] && x[0] < w.max[0] && x[1] > w.min[1] &&
                             x[1] < w.max[1])
                    << "fluid point " << p.id()[i] << " inside the walls at step " << s.steps();
        }
    }
    EXPECT_EQ(s.wall_crossings().total_crossed(), 0);
    EXPECT_GT(s.wall_crossings().total_held_back(), 5);
}

// A box dropped onto a floor with no fluid between: the walls' contact stops
// it on the floor (its centre half its height, 0.05 m, above the face) and
// it stays there; without it the box falls through.
TEST(WallContact, StopsABodyOnTheFloorWithNoFluidBetween) {
    auto scene = load("tests/scenes/box_on_floor_2d.json");
    swell::Simulation s(scene);
    double lowest = INFINITY;
    while (!s.finished()) {
        s.step();
        lowest = std::min(lowest, s.bodies()[0].state.position[1]);
    }
    const swell::RigidBody& box = s.bodies()[0];
    // Deepest: impact speed 1 m/s over omega = 2 pi / (20 tau) = 1257 /s, 0.8 mm.
    EXPECT_GT(lowest, 0.05 - 1e-3);
    EXPECT_NEAR(box.state.position[1], 0.05, 1e-4);  // resting: g / omega^2 = 6 um deep
    EXPECT_LT(box.state.velocity.norm(), 1e-6);
    EXPECT_NEAR(box.contact_loads.force[1], box.state.mass * 9.81, 1e-6);
    EXPECT_GT(box.contact_points, 0);
}

TEST(BodiesInsideTheDomain, ABodyThatLeavesStopsTheRunWithItsNameAndPlace) {
    auto scene = load("tests/scenes/body_thrown_out_2d.json");
    swell::Simulation s(scene);
    try {
        run_to_end(s);
        FAIL() << "the run went on after the body left";
    } catch (const swell::RunError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("body 'stone' left the domain"), std::string::npos) << m;
        EXPECT_NE(m.find("above y = 1"), std::string::npos) << m;
        // 0.55 + 5 t = 1 at t = 0.09 s, step 360; it is caught at the first step past it.
        EXPECT_EQ(s.steps(), 361);
    }
}

// A box floating in a channel periodic in x behaves the same wherever the
// seam falls: across it (the domain shifted by half its length) as in the
// middle. To t = 0.5 s: the box has fallen in, pitched and heaved; later
// the two runs part by rounding alone, as fast as a run and the same run
// shifted by a whole period (docs/decisions.md: SPH's chaos).
TEST(PeriodicSeam, ABodyAcrossTheSeamFloatsAsInTheMiddle) {
    const std::string file = "tests/scenes/floating_box_periodic_2d.json";
    auto middle_scene = load(file, {"/time/end=0.5"});
    auto seam_scene =
        load(file, {"/time/end=0.5", "/domain/min=[-0.5,-0.1]", "/domain/max=[0.5,0.7]",
                    "/fluid/blocks/0/min=[-0.5,0]", "/fluid/blocks/0/max=[0.5,0.3]",
                    "/walls/0/min=[-0.5,-0.04]", "/walls/0/max=[0.5,0]"});
    swell::Simulation middle(middle_scene), seam(seam_scene);
    double largest_torque = 0;
    while (!middle.finished()) {
        middle.step();
        seam.step();
        largest_torque = std::max(largest_torque, std::abs(seam.bodies()[0].fluid_loads.torque[2]));
    }
    const swell::RigidBodyState &a = middle.bodies()[0].state, &b = seam.bodies()[0].state;
    EXPECT_LT((a.position - b.position).norm(), 1e-3);
    const double angle = std::atan2(b.orientation(1, 0), b.orientation(0, 0)) -
                         std::atan2(a.orientation(1, 0), a.orientation(0, 0));
    EXPECT_LT(std::abs(angle), 1e-3);
    // The box's rest draft is 0.05 m: it floats, it does not spin (the seam's
    // wrong lever arms gave 3,025 N m).
    EXPECT_NEAR(b.position[1], 0.3, 0.01);
    EXPECT_LT(largest_torque, 50.0);
}
