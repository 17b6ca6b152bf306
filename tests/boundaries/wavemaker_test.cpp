// The piston wavemaker and the damping zone (plugins/boundaries): what the
// paddle's points do follows from its motion alone, and the zone slows the
// fluid in it by the factor it declares.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "errors.hpp"
#include "fluid/fluid_fields.hpp"
#include "simulation/simulation.hpp"
#include "support/scene_files.hpp"

namespace {

using swell_test::load;
const char* const tank = "scenes/wave_tank/wave_tank_dx0_02.json";

// The paddle's points, by the field it tags them with: their x and u_x.
struct Paddle {
    double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x;
    double min_u = std::numeric_limits<double>::infinity(), max_u = -min_u;
    std::size_t points = 0;
};
Paddle paddle(const swell::Simulation& s) {
    const auto& p = s.particles();
    const double* rest = p.scalar("paddle_rest_boundaries_0");
    const double* x = p.vector(swell::field::position).c[0];
    const double* u = p.vector(swell::field::velocity).c[0];
    Paddle out;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (std::isnan(rest[i]))
            continue;
        const double moved = x[i] - rest[i];
        out.min_x = std::min(out.min_x, moved), out.max_x = std::max(out.max_x, moved);
        out.min_u = std::min(out.min_u, u[i]), out.max_u = std::max(out.max_u, u[i]);
        ++out.points;
    }
    return out;
}

}  // namespace

// Regular waves: after its ramp the paddle moves between its face and the
// stroke S that linear wavemaker theory gives for H = 0.06 m, T = 1.2 s,
// d = 0.5 m: H / S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd) = 1.41675 with
// kd = 1.53374 from omega^2 = g k tanh kd (worked out independently in
// tools/wave_tank.py), so S = 0.042351 m; all its points move together, and
// its speed peaks at omega S / 2.
TEST(PistonWavemaker, MovesItsPaddleByTheStrokeOfLinearTheory) {
    // A little water by the paddle only: the paddle's motion is the test, not
    // the waves. The blob, 0.2 m deep, sloshes hard against the paddle: with
    // the flume's inviscid fluid a point is squeezed out of the domain at the
    // paddle's foot at t = 2.3 s (the flume itself, 0.5 m deep, runs inviscid
    // to 12 s), so it keeps the viscosity the flume had before, 0.01.
    auto scene = load(tank, {"/time/end=3.9", "/time/step_rule=fixed", "/time/step=0.0005",
                             "/fluid/blocks/0/max=[0.3, 0.2]", "/fluid/artificial_viscosity=0.01"});
    swell::Simulation s(scene);
    const double stroke = 0.06 / 1.4167467934547295, omega = 2 * std::numbers::pi / 1.2;
    ASSERT_EQ(paddle(s).points, 4u * 50u);  // 4 rows (2h = 3.46 dx) from y = 0 to 1
    double lowest = 1, highest = -1, fastest = 0;
    while (!s.finished()) {
        s.step();
        if (s.time() < 2.4 + 1e-9)  // the ramp: two periods
            continue;
        const Paddle p = paddle(s);
        ASSERT_NEAR(p.max_x - p.min_x, 0.0, 1e-12) << "the paddle bent at t = " << s.time();
        ASSERT_NEAR(p.max_u - p.min_u, 0.0, 1e-12);
        lowest = std::min(lowest, p.min_x), highest = std::max(highest, p.max_x);
        fastest = std::max(fastest, std::abs(p.max_u));
    }
    EXPECT_NEAR(lowest, 0.0, 1e-6);  // back at its face
    EXPECT_NEAR(highest, stroke, 1e-6);
    EXPECT_NEAR(fastest, 0.5 * omega * stroke, 1e-4 * omega * stroke);
}

// A table: the paddle follows the displacements, interpolated, after a ramp
// of 0.1 s; here it holds at 0.01 m from t = 0.1 s on.
TEST(PistonWavemaker, FollowsATableOfDisplacements) {
    auto scene = load(
        tank, {"/time/end=0.3", "/fluid/blocks/0/max=[0.3, 0.2]", "/boundaries/0/wave_height=0",
               "/boundaries/0/ramp=0.1", "/boundaries/0/times=[0, 0.2, 0.4]",
               "/boundaries/0/displacements=[0, 0.02, 0.01]"});
    swell::Simulation s(scene);
    while (!s.finished()) {
        s.step();
        // The boundaries set the paddle at the step's start time, t - dt.
        const double t = s.time() - s.time_step();
        const double table = t < 0.2 ? 0.1 * t : 0.02 - 0.05 * (t - 0.2);
        const double ramp = t < 0.1 ? 0.5 * (1 - std::cos(std::numbers::pi * t / 0.1)) : 1.0;
        ASSERT_NEAR(paddle(s).max_x, ramp * table, 1e-12) << "t = " << t;
    }
}

// Either regular waves or a table, and a table the paddle can follow: each
// refused with the boundary's place in the scene.
TEST(PistonWavemaker, RefusesAMotionItCannotMake) {
    auto refused = [](const std::vector<std::string>& sets, const std::string& expected) {
        try {
            auto scene = load(tank, sets);
            swell::Simulation s(scene);
            ADD_FAILURE() << "not refused: " << expected;
        } catch (const swell::InputError& e) {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("/boundaries/0"), std::string::npos) << e.what();
        }
    };
    refused({"/boundaries/0/times=[0, 1]", "/boundaries/0/displacements=[0, 0.01]"},
            "expected either regular waves (wave_height > 0) or a table");
    refused({"/boundaries/0/wave_height=0"}, "expected a motion");
    refused({"/boundaries/0/wave_height=0", "/boundaries/0/times=[0, 1]",
             "/boundaries/0/displacements=[0]"},
            "expected one displacement per time");
    refused({"/boundaries/0/wave_height=0", "/boundaries/0/times=[0, 1]",
             "/boundaries/0/displacements=[0, -0.01]"},
            "expected displacements of at least 0");
    refused({"/boundaries/0/wave_height=0", "/boundaries/0/times=[1, 0]",
             "/boundaries/0/displacements=[0, 0]"},
            "expected increasing times");
}

// The damping zone: a fluid point in it has its velocity multiplied by
// exp(-strength s^2 tau) each step, s its depth into the zone, 0 to 1; none
// outside it. Without gravity and with the paddle still (a table at 0), the
// tank's water set moving at 1 m/s along y keeps that speed outside the zone
// and, at s = 1/2 (x = 6.5), has it multiplied by exp(-strength / 4 tau) per
// step: the first step tells, before pressure has anything to say.
TEST(DampingZone, RelaxesTheVelocityByItsFactor) {
    auto scene =
        load(tank, {"/time/end=0.0002", "/time/step_rule=fixed", "/time/step=0.0002",
                    "/gravity=[0, 0]", "/boundaries/0/wave_height=0", "/boundaries/0/times=[0]",
                    "/boundaries/0/displacements=[0]", "/fluid/blocks/0/velocity=[0, 1]"});
    swell::Simulation s(scene);
    s.step();
    const auto& p = s.particles();
    const double* x = p.vector(swell::field::position).c[0];
    const double* y = p.vector(swell::field::position).c[1];
    const double* u = p.vector(swell::field::velocity).c[1];
    const double strength = 4 * std::numbers::pi / 1.2, dt = 0.0002;
    int inside = 0, outside = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind()[i] != swell::Kind::Fluid || y[i] < 0.1 || y[i] > 0.4)
            continue;  // away from the floor and the surface, where pressure acts at once
        if (std::abs(x[i] - 6.49) < 0.005) {
            const double s_half = (x[i] - 5.0) / 3.0;
            EXPECT_NEAR(u[i], std::exp(-strength * s_half * s_half * dt), 1e-6) << x[i];
            ++inside;
        } else if (std::abs(x[i] - 3.01) < 0.005) {
            EXPECT_NEAR(u[i], 1.0, 1e-6) << x[i];
            ++outside;
        }
    }
    EXPECT_GT(inside, 10);
    EXPECT_GT(outside, 10);
}
