// Motions both rigid integrators must get exact (to rounding or to a stated
// small error): free fall and spin-up about a principal axis.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "rigid_test_support.hpp"

namespace {

using rigid_test::body;
using rigid_test::make_integrator;

class BothIntegrators : public ::testing::TestWithParam<std::string> {};

// Constant force M g: leapfrog (and RK4, a polynomial of degree 2) is exact
// for constant acceleration, X(t) = X0 + U0 t + g t^2 / 2, so only rounding
// is left: 2000 additions of terms of relative size eps make at most
// 2000 * 1.1e-16 = 2.2e-13 of the scale |X0| + |U0| t + |g| t^2 / 2.
TEST_P(BothIntegrators, FreeFallIsExact) {
    auto integrator = make_integrator(GetParam());
    const Eigen::Vector3d g(0.3, 0.0, -9.81), x0(1, 2, 3), u0(0.5, -0.2, 3);
    swell::RigidBodyState s =
        body(Eigen::Vector3d(1, 2, 3), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 2.0);
    s.position = x0;
    s.velocity = u0;
    swell::RigidLoads loads;
    loads.force = s.mass * g;
    const double dt = 1e-3;
    double worst_x = 0, worst_u = 0;
    for (int n = 0; n < 2000; ++n) {
        integrator->step(s, loads, dt, n == 0);
        const double t = (n + 1) * dt, th = t - 0.5 * dt;
        const double scale = x0.norm() + u0.norm() * t + 0.5 * g.norm() * t * t;
        worst_x = std::max(worst_x, (s.position - (x0 + u0 * t + 0.5 * g * t * t)).norm() / scale);
        const double speed = u0.norm() + g.norm() * t;
        worst_u = std::max(worst_u, (s.velocity - (u0 + g * t)).norm() / speed);
        worst_u = std::max(worst_u, (s.velocity_half - (u0 + g * th)).norm() / speed);
    }
    std::printf("%s free fall: position %.3e, velocities %.3e (relative)\n", GetParam().c_str(),
                worst_x, worst_u);
    EXPECT_LT(worst_x, 1e-12);
    EXPECT_LT(worst_u, 1e-12);
    // No torque, no spin: the orientation does not move.
    EXPECT_EQ(s.orientation, Eigen::Matrix3d::Identity());
    EXPECT_EQ(s.angular_velocity, Eigen::Vector3d::Zero());
}

// Constant torque K about principal axis a, from rest, from a tilted start:
// the body turns about R0 e_a by theta = K t^2 / (2 J_a) with omega = K t / J_a.
// Euler's coupling term vanishes (only w_a is non-zero), so the half-step
// angular velocity is leapfrog under constant acceleration: exact. What is
// left for Omelyan is the Cayley map, which turns by 2 atan(dt w / 2) instead
// of dt w, short by (dt w)^2 / 12 <= (1e-4 * 0.34)^2 / 12 = 1e-11 relative;
// RK4's error is O(dt^4). Rounding over 1e4 steps is ~1e-12. So 1e-9 has a
// wide margin, and a half-step start off by one (w(-dt/2) = w(0)) would miss
// by 1/N = 1e-4.
TEST_P(BothIntegrators, ConstantTorqueAboutAPrincipalAxis) {
    const Eigen::Vector3d j(1.5, 2.5, 4.0);
    const Eigen::Matrix3d r0 = rigid_test::tilted();
    const double k = 0.5, dt = 1e-4;
    const int steps = 10000;
    const double t = steps * dt;
    for (int a = 0; a < 3; ++a) {
        auto integrator = make_integrator(GetParam());
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(a), axis = r0 * e;
        swell::RigidBodyState s = body(j, r0, Eigen::Vector3d::Zero(), 3.0);
        swell::RigidLoads loads;
        loads.torque = k * axis;
        for (int n = 0; n < steps; ++n)
            integrator->step(s, loads, dt, n == 0);

        const double theta = k * t * t / (2 * j(a)), w = k * t / j(a);
        const Eigen::AngleAxisd turned(r0.transpose() * s.orientation);
        const double angle = turned.axis().dot(e) > 0 ? turned.angle() : -turned.angle();
        const Eigen::Matrix3d expected = r0 * Eigen::AngleAxisd(theta, e).toRotationMatrix();
        const double angle_error = std::abs(angle - theta) / theta;
        const double omega_error = (s.angular_velocity - w * axis).norm() / w;
        const double half_error =
            (s.angular_velocity_body_half - (k * (t - 0.5 * dt) / j(a)) * e).norm() / w;
        std::printf("%s torque about axis %d: angle %.3e, omega %.3e, half-step w %.3e\n",
                    GetParam().c_str(), a + 1, angle_error, omega_error, half_error);
        EXPECT_LT(angle_error, 1e-9) << "axis " << a + 1;
        EXPECT_LT((s.orientation - expected).cwiseAbs().maxCoeff(), 1e-9 * theta)
            << "axis " << a + 1;
        EXPECT_LT(omega_error, 1e-9) << "axis " << a + 1;
        EXPECT_LT(half_error, 1e-9) << "axis " << a + 1;
        // The torque did not move the centre of mass.
        EXPECT_EQ(s.position, Eigen::Vector3d::Zero());
    }
}

INSTANTIATE_TEST_SUITE_P(Rigid, BothIntegrators,
                         ::testing::Values("omelyan_leapfrog", "quaternion_rk4"));

}  // namespace
