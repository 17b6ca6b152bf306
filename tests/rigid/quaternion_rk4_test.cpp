// The "quaternion_rk4" rigid integrator against exact answers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rigid_test_support.hpp"

namespace {

using rigid_test::body;
using rigid_test::make_integrator;
using rigid_test::pi;

// A body spun about +z turns its body +x axis towards +y; after pi/2 it is
// +y. RK4 on the quaternion of a steady spin errs by O(dt^4) per unit time
// ((pi/2) dt^4 / 2880 ~ 3e-15 at dt = 1.6e-3) and the quaternion is
// renormalised each step, so only rounding is left: 1e-12.
TEST(QuaternionRk4, SpinAboutZTurnsXTowardsY) {
    auto integrator = make_integrator("quaternion_rk4");
    const int steps = 1000;
    const double dt = 0.5 * pi / steps;
    swell::RigidBodyState s =
        body(Eigen::Vector3d(1, 1, 1), Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 1));
    for (int n = 0; n < steps; ++n) {
        integrator->step(s, swell::RigidLoads{}, dt, n == 0);
        if (n == 9) {
            const double y = (s.orientation * Eigen::Vector3d::UnitX()).y();
            EXPECT_GT(y, 0.0);
            EXPECT_NEAR(y, std::sin(10 * dt), 1e-12);
        }
    }
    const Eigen::Vector3d x_axis = s.orientation * Eigen::Vector3d::UnitX();
    EXPECT_NEAR((x_axis - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
    // The spin is steady. The state keeps omega in the space frame, so the body
    // frame w = R^T omega is rebuilt every step; R^T R = I to rounding only,
    // so w wanders by about eps per step: 1.5e-13 measured after 1000 steps.
    EXPECT_NEAR((s.angular_velocity - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
    // The half-step body angular velocity is the steady spin too.
    EXPECT_NEAR((s.angular_velocity_body_half - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
}

// The Dzhanibekov top as for omelyan_leapfrog: J = (1, 2, 3), w0 = (0.01, 1, 0.01),
// five periods at dt = 5e-4.
TEST(QuaternionRk4, TorqueFreeTopMatchesLandauLifshitz) {
    auto integrator = make_integrator("quaternion_rk4");
    const Eigen::Vector3d j(1, 2, 3), w0(0.01, 1, 0.01);
    const double energy = 0.5 * w0.dot(j.cwiseProduct(w0));
    const double m2 = j.cwiseProduct(w0).squaredNorm();
    const double interval = rigid_test::flip_interval(j, energy, m2);
    const double dt = 5e-4;
    const long period = std::lround(2 * interval / dt);
    const rigid_test::TopRun run =
        rigid_test::run_top(*integrator, j, rigid_test::tilted(), w0, dt, 5 * period, period);

    ASSERT_GE(run.crossings.size(), 9u);
    double worst = 0;
    for (std::size_t i = 1; i < run.crossings.size(); ++i)
        worst = std::max(worst,
                         std::abs(run.crossings[i] - run.crossings[i - 1] - interval) / interval);
    std::printf(
        "flip interval closed form %.9f, %zu flips, worst relative error %.3e\n"
        "energy: max relative change %.3e, per period %s\n"
        "angular momentum: max relative change %.3e, per period %s\n|R^T R - I| %.3e\n",
        interval, run.crossings.size(), worst, run.energy_max_change,
        rigid_test::join(run.energy_window).c_str(), run.momentum_max_change,
        rigid_test::join(run.momentum_window).c_str(), run.orthogonality);
    // Fourth order: measured 3.5e-10 against the required 1e-4 (the truncation
    // error is below the effect of rounding on the invariants at this level).
    EXPECT_LT(worst, 1e-4);
    // RK4 is not symplectic: energy and momentum drift linearly in time. Here
    // the drift is rounding, not truncation: it doubles when dt is halved
    // (energy 1.9e-12 per period at dt = 5e-4, 3.9e-12 at 2.5e-4), because the
    // state carries omega in the space frame and every step rebuilds
    // w = R^T omega. Measured after five periods: energy 9.4e-12, momentum
    // 4.7e-12; bound 1e-10, a factor 10. Renormalising q without dividing by
    // |q|^2 in R(q) drifts 20 times faster (1.7e-10) and fails.
    EXPECT_LT(run.energy_max_change, 1e-10);
    EXPECT_LT(run.momentum_max_change, 1e-10);
    // The quaternion is renormalised every step and R(q) is orthogonal to
    // rounding, freshly each step: no accumulation.
    EXPECT_LT(run.orthogonality, 1e-14);
    EXPECT_EQ(run.not_converged, 0);
}

// The half-step body angular velocity the core gives the continuity equation:
// the cubic Hermite midpoint of w over the step, accurate to O(dt^4), against
// the full-step w after one step of dt/2 (RK4 error O(dt^5)). Tumbling body
// under torque, dt = 1e-2: the Hermite midpoint errs by ~dt^4 |w^(4)| / 384,
// ~1e-10; the plain average (w(t) + w(t + dt)) / 2 errs by dt^2 |w''| / 8, ~1e-5.
TEST(QuaternionRk4, HalfStepAngularVelocityIsTheMidpoint) {
    const Eigen::Vector3d j(1, 2, 3);
    const swell::RigidBodyState start =
        body(j, rigid_test::tilted(), Eigen::Vector3d(0.4, -0.7, 1.1));
    swell::RigidLoads loads;
    loads.force = Eigen::Vector3d(1, 2, 3);
    loads.torque = Eigen::Vector3d(0.3, -0.2, 0.5);
    const double dt = 1e-2;
    swell::RigidBodyState one = start, half = start;
    make_integrator("quaternion_rk4")->step(one, loads, dt, true);
    make_integrator("quaternion_rk4")->step(half, loads, 0.5 * dt, true);
    const Eigen::Vector3d midpoint = rigid_test::body_angular_velocity(half);
    const double error = (one.angular_velocity_body_half - midpoint).norm();
    std::printf("half-step w against the midpoint: %.3e\n", error);
    EXPECT_LT(error, 1e-9);
    EXPECT_LT((one.velocity_half - half.velocity).norm(), 1e-15);
}

}  // namespace
