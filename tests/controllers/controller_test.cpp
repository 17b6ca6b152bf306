// The controllers against the paper's formulas (section 2.3, eqs. 1-4).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "plugin/plugin_registry.hpp"
#include "scene/scene_validator.hpp"
#include "swell/controller.hpp"

namespace {

using swell::Json;

struct Made {
    swell::PluginRegistry registry{{SWELL_TEST_PLUGIN_DIR}};
    std::unique_ptr<swell::Controller> controller;
};

// Validates `spec` as a scene would (defaults filled in), then makes the controller.
std::unique_ptr<Made> make(const Json& spec,
                           Eigen::Vector3d gravity = Eigen::Vector3d(0, -9.81, 0)) {
    auto made = std::make_unique<Made>();
    swell::SceneSource source;
    source.file = "controller_test";
    swell::SceneValidator validator(source, made->registry, 3);
    const Json resolved =
        validator.value(spec, swell::plugin("controller", "controller"), "/bodies/0/controller");
    swell::PluginContext context;
    context.dimension = 3;
    context.gravity = gravity;
    made->controller = made->registry.create<swell::Controller>(
        resolved["type"].get<std::string>(), swell::Parameters(resolved, "/bodies/0/controller"),
        context);
    return made;
}

// The board at height z with velocity v along z, its +z end raised by `tilt` (towards +y).
swell::RigidBodyState board(double z, double v, double tilt) {
    swell::RigidBodyState s;
    s.mass = 0.96;
    s.position = Eigen::Vector3d(0, -0.04, z);
    s.velocity = Eigen::Vector3d(0, 0, v);
    s.orientation = Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
    return s;
}

// d theta / dt at the first step, from the change over a tiny step.
double theta_rate(const Json& spec, const swell::RigidBodyState& state) {
    auto made = make(spec);
    const double dt = 1e-7;
    const double before = spec["initial_theta"].get<double>();
    made->controller->update(state, 0, dt);
    return (made->controller->report().at("theta") - before) / dt;
}

}  // namespace

TEST(OdeInclination, ObservedInclinationIsPositiveWhenThePlusZEndIsHigher) {
    auto made = make({{"type", "ode_inclination"}});
    made->controller->update(board(-0.4, 0, 0.1), 0, 5e-4);
    EXPECT_NEAR(made->controller->report().at("theta_hat"), 0.1, 1e-14);
    // The body's +z axis really is higher at its +z end: y of R e_z > 0.
    EXPECT_GT((board(0, 0, 0.1).orientation * Eigen::Vector3d::UnitZ())[1], 0);
}

TEST(OdeInclination, SplitsTheWeightAsThePaperSays) {
    // theta^ = 0, theta = -0.07: T = 0.5 - 10 (0 - min(-0.07, -0.05)) = -0.2 (not clamped).
    auto made = make({{"type", "ode_inclination"}, {"initial_theta", -0.07}});
    const auto forces = made->controller->update(board(-0.4, 0, 0), 0, 5e-4);
    ASSERT_EQ(forces.size(), 2u);
    const Eigen::Vector3d down(0, -1, 0);  // the default direction is the scene's gravity
    EXPECT_TRUE(forces[0].force.isApprox(-0.2 * 10 * down, 1e-12));
    EXPECT_TRUE(forces[1].force.isApprox(1.2 * 10 * down, 1e-12));
    EXPECT_TRUE(forces[0].body_point.isApprox(Eigen::Vector3d(0, -0.03, -0.4)));
    EXPECT_TRUE(forces[1].body_point.isApprox(Eigen::Vector3d(0, -0.03, 0.4)));
    EXPECT_NEAR(made->controller->report().at("T"), -0.2, 1e-12);
    // theta above the floor: min(theta, -0.05) = -0.05, T = 0.5 - 10 (0.02 + 0.05) = -0.2 as well
    auto floor = make({{"type", "ode_inclination"}, {"initial_theta", 0.1}});
    floor->controller->update(board(-0.4, 0, 0.02), 0, 5e-4);
    EXPECT_NEAR(floor->controller->report().at("T"), 0.5 - 10 * (0.02 + 0.05), 1e-12);
}

TEST(OdeInclination, ClampKeepsTheShareInZeroOne) {
    auto made = make({{"type", "ode_inclination"}, {"initial_theta", -0.07}, {"clamp", true}});
    const auto forces = made->controller->update(board(-0.4, 0, 0), 0, 5e-4);
    EXPECT_EQ(made->controller->report().at("T"), 0.0);
    EXPECT_TRUE(forces[0].force.isZero());
}

TEST(OdeInclination, GainsFromMuPlaceThePaperPoles) {
    // a = 60/mu, b = 47/mu, c = -12 with mu = 5: a = 12, b = 9.4. Each term alone, by
    // its rate: the finite-difference error is O(c dt) = 1e-6 relative.
    const Json base = {{"type", "ode_inclination"},
                       {"mu", 5.0},
                       {"target_z", -0.4},
                       {"target_theta", -0.07},
                       {"initial_theta", -0.07}};
    EXPECT_NEAR(theta_rate(base, board(-0.3, 0, 0)) / (12 * 0.1), 1.0, 1e-5);
    EXPECT_NEAR(theta_rate(base, board(-0.4, 0.1, 0)) / (9.4 * 0.1), 1.0, 1e-5);
    Json off = base;
    off["initial_theta"] = 0.03;
    EXPECT_NEAR(theta_rate(off, board(-0.4, 0, 0)) / (-12 * 0.1), 1.0, 1e-5);
}

TEST(OdeInclination, GainsFromChosenPoles) {
    // poles -1, -2, -3 with mu = 2: -(l+1)(l+2)(l+3) = -l^3 - 6 l^2 - 11 l - 6, so c = -6, b =
    // 11/2, a = 3.
    const Json base = {{"type", "ode_inclination"},   {"mu", 2.0},
                       {"poles", {-1.0, -2.0, -3.0}}, {"target_z", -0.4},
                       {"target_theta", -0.07},       {"initial_theta", -0.07}};
    EXPECT_NEAR(theta_rate(base, board(-0.3, 0, 0)) / (3 * 0.1), 1.0, 1e-5);
    EXPECT_NEAR(theta_rate(base, board(-0.4, 0.1, 0)) / (5.5 * 0.1), 1.0, 1e-5);
}

TEST(OdeInclination, ThetaRelaxesToItsFixedPointForFrozenInputs) {
    // theta* = theta~ - a (Z - Z~) / c = -0.07 + 12 * 0.1 / 12 = 0.03; the step is exact.
    auto made = make({{"type", "ode_inclination"}, {"initial_theta", -0.07}});
    for (int k = 0; k < 20000; ++k)
        made->controller->update(board(-0.3, 0, 0), k * 5e-4, 5e-4);
    EXPECT_NEAR(made->controller->report().at("theta"), 0.03, 1e-12);
}

TEST(OdeInclination, StateRoundTripsThroughSaveAndRestore) {
    auto a = make({{"type", "ode_inclination"}});
    auto b = make({{"type", "ode_inclination"}});
    for (int k = 0; k < 10; ++k)
        a->controller->update(board(-0.3, 0.2, 0.05), k * 5e-4, 5e-4);
    b->controller->restore_state(a->controller->save_state());
    a->controller->update(board(-0.3, 0.2, 0.05), 0.005, 5e-4);
    b->controller->update(board(-0.3, 0.2, 0.05), 0.005, 5e-4);
    EXPECT_EQ(a->controller->report().at("theta"), b->controller->report().at("theta"));
}

TEST(FixedForces, GiveConstantSharesAlongTheChosenDirection) {
    auto made =
        make({{"type", "none"}, {"T", 0.3}, {"weight", 20.0}, {"direction", {0.0, 0.0, -2.0}}});
    const auto forces = made->controller->update(board(0, 0, 0.2), 0, 5e-4);
    EXPECT_TRUE(forces[0].force.isApprox(Eigen::Vector3d(0, 0, -6), 1e-12));
    EXPECT_TRUE(forces[1].force.isApprox(Eigen::Vector3d(0, 0, -14), 1e-12));
}

TEST(FixedForces, RefuseAZeroDirection) {
    EXPECT_THROW(make({{"type", "none"}}, Eigen::Vector3d::Zero()), swell::InputError);
}

// --- integral_inclination: the paper's remedy for the shifted stable position.

namespace {

// The paper's linearised plant (eq. 2 with mu_v = mu_z = 0) closed by a
// controller whose commanded theta the board takes at once: dV/dt = -mu
// theta - mu0. Returns the final (Z, theta, theta~ or NaN).
struct Settled {
    double z, theta, target_theta;
};
Settled settle(const Json& spec, double mu, double mu0, double seconds) {
    auto made = make(spec);
    double z = -0.27, v = 0, theta = 0;
    const double dt = 5e-4;
    for (int k = 0; k * dt < seconds; ++k) {
        made->controller->update(board(z, v, theta), k * dt, dt);
        theta = made->controller->report().at("theta");
        v += dt * (-mu * theta - mu0);
        z += dt * v;
    }
    const auto r = made->controller->report();
    return {z, theta, r.count("target_theta") ? r.at("target_theta") : std::nan("")};
}

}  // namespace

TEST(IntegralInclination, WithoutIntegralOrGainsIsTheOdeController) {
    auto ode = make({{"type", "ode_inclination"}, {"mu", 20.0}, {"target_z", -0.5}});
    auto integral = make({{"type", "integral_inclination"},
                          {"mu", 20.0},
                          {"target_z", -0.5},
                          {"integral_gain", 0.0}});
    for (int k = 0; k < 200; ++k) {
        const auto state = board(-0.3 - 1e-3 * k, 0.1, 0.02 * std::sin(0.1 * k));
        const auto a = ode->controller->update(state, k * 5e-4, 5e-4);
        const auto b = integral->controller->update(state, k * 5e-4, 5e-4);
        ASSERT_EQ(a[0].force, b[0].force);
        ASSERT_EQ(a[1].force, b[1].force);
        ASSERT_EQ(ode->controller->report().at("theta"),
                  integral->controller->report().at("theta"));
    }
}

TEST(IntegralInclination, RemovesTheOffsetAFixedThetaLeaves) {
    // The flow holds the board at theta_eq = -mu0/mu = -0.12; the controller's
    // theta~ = -0.07. With a fixed theta~ the board settles where
    // a (Z - Z~) + c (theta_eq - theta~) = 0: Z - Z~ = -c (theta_eq - theta~) / a
    // = 12 (-0.05) / 3 = -0.2, the paper's "shifted stable position".
    const double mu = 20, mu0 = 2.4, theta_eq = -mu0 / mu;
    const Json ode = {
        {"type", "ode_inclination"}, {"mu", mu}, {"target_z", -0.4}, {"target_theta", -0.07}};
    const Settled fixed = settle(ode, mu, mu0, 30);
    const double a = 60 / mu, c = -12;
    EXPECT_NEAR(fixed.z - -0.4, -c * (theta_eq - -0.07) / a, 1e-6);
    EXPECT_NEAR(fixed.theta, theta_eq, 1e-6);

    Json integral = ode;
    integral["type"] = "integral_inclination";
    integral["integral_gain"] = 0.5;
    const Settled nudged = settle(integral, mu, mu0, 60);
    EXPECT_NEAR(nudged.z, -0.4, 1e-4);
    EXPECT_NEAR(nudged.target_theta, theta_eq, 1e-4);
}

TEST(IntegralInclination, KeepsThetaTargetInItsBounds) {
    // theta_eq = -0.3 lies below the lower bound -0.2: theta~ stops there.
    const Json spec = {{"type", "integral_inclination"},
                       {"mu", 20.0},
                       {"target_z", -0.4},
                       {"integral_gain", 2.0},
                       {"target_theta_min", -0.2},
                       {"target_theta_max", 0.0}};
    EXPECT_DOUBLE_EQ(settle(spec, 20, 6.0, 30).target_theta, -0.2);
}

TEST(IntegralInclination, GainsGivenOutright) {
    const Json base = {
        {"type", "integral_inclination"}, {"gains", {2.0, 3.0, -7.0}}, {"target_z", -0.4},
        {"target_theta", -0.07},          {"initial_theta", -0.07},    {"integral_gain", 0.0}};
    EXPECT_NEAR(theta_rate(base, board(-0.3, 0, 0)) / (2 * 0.1), 1.0, 1e-5);
    EXPECT_NEAR(theta_rate(base, board(-0.4, 0.1, 0)) / (3 * 0.1), 1.0, 1e-5);
    Json off = base;
    off["initial_theta"] = 0.03;
    EXPECT_NEAR(theta_rate(off, board(-0.4, 0, 0)) / (-7 * 0.1), 1.0, 1e-5);
    Json two = base;
    two["gains"] = {1.0, 2.0};
    EXPECT_THROW(make(two), std::exception);
}

TEST(IntegralInclination, StateRoundTripsWithItsTarget) {
    const Json spec = {{"type", "integral_inclination"}, {"integral_after", 0.0}};
    auto a = make(spec);
    auto b = make(spec);
    for (int k = 0; k < 50; ++k)
        a->controller->update(board(-0.3, 0.2, 0.05), k * 5e-4, 5e-4);
    b->controller->restore_state(a->controller->save_state());
    EXPECT_EQ(a->controller->report().at("target_theta"),
              b->controller->report().at("target_theta"));
    a->controller->update(board(-0.3, 0.2, 0.05), 0.025, 5e-4);
    b->controller->update(board(-0.3, 0.2, 0.05), 0.025, 5e-4);
    EXPECT_EQ(a->controller->report().at("theta"), b->controller->report().at("theta"));
    EXPECT_EQ(a->controller->report().at("target_theta"),
              b->controller->report().at("target_theta"));
    EXPECT_NE(a->controller->report().at("target_theta"), -0.07);
}

// --- lag_compensated_inclination: the poles placed on the plant with the lag.

namespace {

struct LaggingPlant {
    double mu = 7.2, mu_v = 0.7, mu_z = -0.2, mu0 = 1.2, tau = 0.16;
};

// The plant of eq. (2) whose inclination theta^ follows the commanded theta
// with a first-order lag tau, closed by the controller of `spec`, from rest
// at Z = -0.27 (where the paper releases the board). Returns the mean
// |Z - Z~| over `seconds`, and the final Z.
struct Tracked {
    double mean_abs_error, z;
};
Tracked track(const Json& spec, const LaggingPlant& plant, double seconds) {
    auto made = make(spec);
    const double target = spec.value("target_z", -0.4);
    double z = -0.27, v = 0, observed = 0, sum = 0;
    const double dt = 5e-4;
    int steps = 0;
    for (; steps * dt < seconds; ++steps) {
        made->controller->update(board(z, v, observed), steps * dt, dt);
        const double theta = made->controller->report().at("theta");
        v += dt * (-plant.mu * observed - plant.mu_v * v - plant.mu_z * z - plant.mu0);
        z += dt * v;
        observed += dt * (theta - observed) / plant.tau;
        sum += std::abs(z - target);
    }
    return {sum / steps, z};
}

}  // namespace

TEST(LagCompensatedInclination, PlacesTheAskedPolesOfTheLoopWithTheLagAndTheIntegral) {
    const LaggingPlant plant;
    const Json spec = {{"type", "lag_compensated_inclination"},
                       {"mu", plant.mu},
                       {"mu_v", plant.mu_v},
                       {"mu_z", plant.mu_z},
                       {"lag_time", plant.tau},
                       {"poles", {-2.0, -3.0, -4.0, -5.0, -8.0}},
                       {"target_z", -0.4},
                       {"target_theta", -0.07},
                       {"initial_theta", -0.07},
                       {"integral_after", 0.0}};
    // Each gain from theta's rate with one input off its target by 0.1.
    const double a = theta_rate(spec, board(-0.3, 0, -0.07)) / 0.1;
    const double b = theta_rate(spec, board(-0.4, 0.1, -0.07)) / 0.1;
    const double d = theta_rate(spec, board(-0.4, 0, 0.03)) / 0.1;
    Json off = spec;
    off["initial_theta"] = 0.03;
    const double c = theta_rate(off, board(-0.4, 0, -0.07)) / 0.1;
    // k_i from theta~'s change over one step 0.1 past Z~.
    auto made = make(spec);
    made->controller->update(board(-0.3, 0, -0.07), 0, 1e-3);
    const double k_i = (made->controller->report().at("target_theta") - -0.07) / (1e-3 * 0.1);
    // The closed loop on (Z, V, theta^, theta, theta~), linearised about its equilibrium.
    const double k = 1 / plant.tau;
    Eigen::Matrix<double, 5, 5> loop;
    loop << 0, 1, 0, 0, 0,                          //
        -plant.mu_z, -plant.mu_v, -plant.mu, 0, 0,  //
        0, 0, -k, k, 0,                             //
        a, b, d, c, -(c + d),                       //
        k_i, 0, 0, 0, 0;
    Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> solver(loop);
    std::vector<double> real;
    for (int n = 0; n < 5; ++n) {
        EXPECT_NEAR(solver.eigenvalues()[n].imag(), 0, 1e-2);
        real.push_back(solver.eigenvalues()[n].real());
    }
    std::sort(real.begin(), real.end());
    // The rates come from finite steps (1e-7 s for theta, 1e-3 s for theta~,
    // which is exact for its linear ODE): the poles carry about 1e-5 of it.
    const double asked[] = {-8, -5, -4, -3, -2};
    for (int n = 0; n < 5; ++n)
        EXPECT_NEAR(real[n], asked[n], 2e-3) << "pole " << n;
}

TEST(LagCompensatedInclination, TracksALaggingBoardBetterThanThePaperDesign) {
    // The paper's gains (mu = 7.2, poles -3, -4, -5) on a board lagging by
    // 0.16 s leave a pair at -1.6 +- 3.9i: the board overshoots and rings.
    // With integral action in both (k_i = 0.5 by hand; placed by the
    // default poles in the other), each removes the offset theta~ = -0.07
    // leaves against this plant's theta_eq = -0.18. The linear model gives
    // 0.041 against 0.023 (tools: the same plant in numpy).
    const LaggingPlant plant;
    const Json paper = {{"type", "integral_inclination"},
                        {"mu", plant.mu},
                        {"target_z", -0.4},
                        {"target_theta", -0.07},
                        {"integral_gain", 0.5}};
    Json lagging = paper;
    lagging.erase("integral_gain");  // placed with the fifth pole
    lagging["type"] = "lag_compensated_inclination";
    lagging["lag_time"] = plant.tau;
    lagging["mu_v"] = plant.mu_v;
    lagging["mu_z"] = plant.mu_z;
    const Tracked a = track(paper, plant, 8);
    const Tracked b = track(lagging, plant, 8);
    EXPECT_LT(b.mean_abs_error, 0.8 * a.mean_abs_error);
    EXPECT_NEAR(b.z, -0.4, 2e-3);
}

TEST(LagCompensatedInclination, RefusesOtherThanFiveNegativePoles) {
    EXPECT_THROW(make({{"type", "lag_compensated_inclination"}, {"poles", {-3.0, -4.0, -5.0}}}),
                 std::exception);
    EXPECT_THROW(
        make({{"type", "lag_compensated_inclination"}, {"poles", {-2.0, -3.0, -4.0, -5.0, 1.0}}}),
        std::exception);
}
