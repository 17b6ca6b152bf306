// The surfing scene at the quick variant's resolution: the sign convention
// of docs/method.md, section 7.1, in an open-loop run, and the point balance
// of the open boundaries over a whole run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "scene/scene_loader.hpp"
#include "simulation/simulation.hpp"
#include "support/scene_files.hpp"

namespace {

using swell_test::load;

// Mean dV/dt of the board (V along z) over the first `window` seconds after
// its release at t = 0.3, the board lowered into the water (centre at y =
// -0.10) and turned by `tilt` radians (+z end up for tilt > 0), with the
// surfer's feet fixed at T = 0.5 (controller "none").
double acceleration_after_release(double tilt, double window) {
    const double degrees = tilt * 180.0 / M_PI;
    auto scene =
        load("scenes/surfing/surfing_quick.json",
             {"/bodies/0/boxes=[{\"min\": [-0.1, -0.13, -0.67], \"max\": [0.1, -0.07, 0.13]}]",
              "/bodies/0/rotation_degrees=[" + std::to_string(-degrees) + ", 0, 0]",
              "/bodies/0/hold_until=0.3", "/bodies/0/controller={\"type\": \"none\"}",
              "/time/end=" + std::to_string(0.3 + window), "/output/vtk=false"});
    swell::Simulation s(scene);
    double v0 = 0, t0 = -1;
    while (!s.finished()) {
        s.step();
        const auto& b = s.bodies()[0];
        if (t0 < 0 && b.free_at(s.time())) {
            t0 = s.time();
            v0 = b.state.velocity[2];
        }
    }
    return (s.bodies()[0].state.velocity[2] - v0) / (s.time() - t0);
}

}  // namespace

// docs/method.md (sections 7.1 and 10) reads the sign of the linearised model dV/dt = -mu theta
// - mu0 as mu > 0 (the +z end up makes the flow push the board towards -z) and
// asks for an open-loop check. In this SPH flow the check comes out the other
// way: a board at rest in the 2.5 m/s stream, its upstream (-z) end dipped by
// raising the +z end, is pushed harder towards +z (the stream hits the dipped
// end and the top face: drag, not planing lift, dominates). The same ordering
// holds from the relaxed state of the quick scene (docs/decisions.md has both
// measurements). This test keeps the measured sign, so that a change to the
// fluid or the coupling that flips it is seen.
TEST(Surfing, OpenLoopSignOfTheTiltResponse) {
    const double up = acceleration_after_release(+0.1, 0.05);
    const double down = acceleration_after_release(-0.1, 0.05);
    std::printf("open loop: dV/dt = %.3f m/s^2 with the +z end up 0.1 rad, %.3f with it down\n", up,
                down);
    EXPECT_GT(up, down + 2.0);  // measured: 14.2 against 3.0
}

// The quick variant end to end: relaxation with the board held, release, the
// controller running to the end; the point balance of the open boundaries
// closes exactly (the core also checks it at every call), the run finishes
// without a blow-up, and the board stays in the domain.
TEST(Surfing, QuickVariantRunsWithTheControllerAndThePointBalanceCloses) {
    auto scene = load("scenes/surfing/surfing_quick.json", {"/output/vtk=false"});
    swell::Simulation s(scene);
    const long long fluid0 = static_cast<long long>(s.particles().count(swell::Kind::Fluid));
    while (!s.finished()) {
        s.step();
        ASSERT_TRUE(s.domain().contains(s.bodies()[0].state.position))
            << "the board left the domain at t = " << s.time();
    }
    const auto& board = s.bodies()[0];
    const swell::PointLedger& l = s.point_ledger();
    EXPECT_EQ(static_cast<long long>(s.particles().count(swell::Kind::Fluid)),
              fluid0 + l.to_fluid - l.to_ghost);
    EXPECT_GT(l.to_fluid, 0);
    EXPECT_GT(l.removed, 0);
    // Controlled at every step from the release at exactly t = hold_until to the end.
    const double tau = scene.resolved["time"]["step"].get<double>();
    const double controlled = scene.resolved["time"]["end"].get<double>() -
                              scene.resolved["bodies"][0]["hold_until"].get<double>();
    EXPECT_EQ(board.tracking_steps, std::llround(controlled / tau));
    // The extrapolated floor holds, with no_penetration as its backstop: no
    // fluid crossed it (the rest-density floor let 2.7 points a step through
    // at full resolution; docs/decisions.md).
    EXPECT_EQ(s.wall_crossings().total_crossed(), 0);
    std::printf("quick surfing: no_penetration held back %lld fluid points\n",
                static_cast<long long>(s.wall_crossings().total_held_back()));
    std::printf("quick surfing: mean |Z - Z~| = %.4f over %lld controlled steps\n",
                board.tracking_error_sum / static_cast<double>(board.tracking_steps),
                board.tracking_steps);
}

// The quick steady wave as the README's first command runs it:
// the drain holds the level behind the face, so the fluid count stays
// within 2% from 0.5 s after the release on, plus the one layer of points
// the inflow admits at a time (0.6 x 0.18 / 0.03^2 = 120 points, 1.5% of
// this coarse scene's count; the paper's set-up gains water until its jump
// drowns the inflow), and the best of our controllers
// (integral_inclination, theta~ from -0.17) holds the board: mean |Z - Z~|
// over the whole 2 s under control, the approach from Z = -0.27 included,
// below 0.05 (measured 0.042 over the scene's 2 s on the development
// machine; over [1.5, 4.5] s of a longer hold, 0.033 against the paper's
// controller's 0.053, docs/results/controllers.md).
TEST(SteadyWave, QuickSceneHoldsItsWaterAndTheBestControllerHoldsTheBoard) {
    auto scene = load("scenes/surfing/steady_wave_quick.json", {"/output/vtk=false"});
    ASSERT_EQ(scene.resolved["bodies"][0]["controller"]["type"], "integral_inclination");
    swell::Simulation s(scene);
    const double release = scene.resolved["bodies"][0]["hold_until"].get<double>();
    double least = 1e300, most = 0;
    while (!s.finished()) {
        s.step();
        ASSERT_TRUE(s.domain().contains(s.bodies()[0].state.position))
            << "the board left the domain at t = " << s.time();
        if (s.time() >= release + 0.5) {  // the drain's level settled
            const double n = static_cast<double>(s.particles().count(swell::Kind::Fluid));
            least = std::min(least, n), most = std::max(most, n);
        }
    }
    const auto& board = s.bodies()[0];
    const double mean = board.tracking_error_sum / static_cast<double>(board.tracking_steps);
    std::printf("quick steady wave: fluid count %.0f to %.0f; mean |Z - Z~| = %.4f\n", least, most,
                mean);
    const double spacing = scene.resolved["fluid"]["spacing"].get<double>();
    const double inflow_layer = 0.6 * 0.18 / (spacing * spacing);
    EXPECT_LT(most - least, 0.02 * most + inflow_layer);
    EXPECT_LT(mean, 0.05);
    EXPECT_EQ(s.wall_crossings().total_crossed(), 0);
}
