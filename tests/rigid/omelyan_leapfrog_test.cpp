// The "omelyan_leapfrog" rigid integrator against exact answers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rigid_test_support.hpp"

namespace {

using rigid_test::body;
using rigid_test::make_integrator;
using rigid_test::pi;

// A body spun about +z turns its body +x axis towards +y (dR/dt = W R): the
// paper's printed "- tau W" would turn it towards -y.
TEST(OmelyanLeapfrog, SpinAboutZTurnsXTowardsY) {
    auto integrator = make_integrator("omelyan_leapfrog");
    const int steps = 1000;
    const double dt = 0.5 * pi / steps;  // t = pi/2 after `steps`
    swell::RigidBodyState s =
        body(Eigen::Vector3d(1, 1, 1), Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 1));
    for (int n = 0; n < steps; ++n) {
        integrator->step(s, swell::RigidLoads{}, dt, n == 0);
        if (n == 9) {  // t = 10 dt = 0.0157: the x axis has turned by 10 (2 atan(dt/2)) to +y
            const double y = (s.orientation * Eigen::Vector3d::UnitX()).y();
            EXPECT_GT(y, 0.0);
            EXPECT_NEAR(y, std::sin(10 * 2.0 * std::atan(0.5 * dt)), 1e-14);
        }
    }
    const Eigen::Vector3d x_axis = s.orientation * Eigen::Vector3d::UnitX();
    // The Cayley map turns by 2 atan(dt/2) = dt - dt^3/12 per step, so after
    // pi/2 the angle falls short by (pi/2) dt^2/12 = 3.2e-7: R e_x is +y to 1e-6.
    EXPECT_GT(x_axis.y(), 0.0);
    EXPECT_NEAR((x_axis - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-6);
    // And exactly that angle, to rounding (1000 steps of products of rotations).
    EXPECT_NEAR(std::atan2(x_axis.y(), x_axis.x()), steps * 2.0 * std::atan(0.5 * dt), 1e-12);
    // The spin itself is steady: omega stays (0, 0, 1).
    EXPECT_NEAR((s.angular_velocity - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-13);
}

// The same from a tilted start with an asymmetric body spun about a principal
// axis: R(t) = Rot(axis R0 e_3, t) R0. This catches R versus R^T mix-ups.
TEST(OmelyanLeapfrog, SpinFromTiltedStartRotatesAboutTheSpaceAxis) {
    auto integrator = make_integrator("omelyan_leapfrog");
    const Eigen::Matrix3d r0 = rigid_test::tilted();
    const int steps = 1000;
    const double dt = 1e-3;
    swell::RigidBodyState s = body(Eigen::Vector3d(1, 2, 3), r0, Eigen::Vector3d(0, 0, 2));
    for (int n = 0; n < steps; ++n)
        integrator->step(s, swell::RigidLoads{}, dt, n == 0);
    const Eigen::Vector3d axis = r0 * Eigen::Vector3d::UnitZ();
    const double angle = steps * 2.0 * std::atan(0.5 * 2.0 * dt);
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(angle, axis).toRotationMatrix() * r0;
    EXPECT_LT((s.orientation - expected).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((s.angular_velocity - 2.0 * axis).norm(), 1e-12);
}

// The core builds the half-step point velocities from R(t) w^(t + dt/2); the
// Cayley map turns the body about w^(t + dt/2) itself, so R(t + dt) gives the
// same space-frame vector, to rounding.
TEST(OmelyanLeapfrog, HalfStepAngularVelocityIsTheRotationAxis) {
    auto integrator = make_integrator("omelyan_leapfrog");
    swell::RigidBodyState s =
        body(Eigen::Vector3d(1, 2, 3), rigid_test::tilted(), Eigen::Vector3d(0.4, -0.7, 1.1));
    swell::RigidLoads loads;
    loads.torque = Eigen::Vector3d(0.3, -0.2, 0.5);
    for (int n = 0; n < 3; ++n) {
        const Eigen::Matrix3d before = s.orientation;
        integrator->step(s, loads, 1e-2, n == 0);
        const Eigen::Vector3d& w = s.angular_velocity_body_half;
        const double gap = (before * w - s.orientation * w).norm() / w.norm();
        std::printf("|R(t) w - R(t + dt) w| / |w| = %.2e\n", gap);
        EXPECT_LT(gap, 1e-14);  // a few eps: two 3x3 products and the update's rounding
    }
}

// The Dzhanibekov top: J = (1, 2, 3), started near the intermediate axis, tumbles
// over every half period. Five periods at dt = 5e-4 (391055 steps).
rigid_test::TopRun run_dzhanibekov_top(const swell::Json& parameters, double& interval) {
    auto integrator = make_integrator("omelyan_leapfrog", parameters);
    const Eigen::Vector3d j(1, 2, 3), w0(0.01, 1, 0.01);
    const double energy = 0.5 * w0.dot(j.cwiseProduct(w0));
    const double m2 = j.cwiseProduct(w0).squaredNorm();
    EXPECT_GT(m2, 2 * energy * j(1));                     // 4.001 > 4.0008: the w2 ~ sn branch
    interval = rigid_test::flip_interval(j, energy, m2);  // 19.5529
    const double dt = 5e-4;
    const long period = std::lround(2 * interval / dt);
    return rigid_test::run_top(*integrator, j, rigid_test::tilted(), w0, dt, 5 * period, period);
}

TEST(OmelyanLeapfrog, TorqueFreeTopMatchesLandauLifshitz) {
    double interval = 0;
    const rigid_test::TopRun run = run_dzhanibekov_top(swell::Json::object(), interval);
    ASSERT_GE(run.crossings.size(), 9u);
    double worst = 0;
    for (std::size_t i = 1; i < run.crossings.size(); ++i)
        worst = std::max(worst,
                         std::abs(run.crossings[i] - run.crossings[i - 1] - interval) / interval);
    int typical = 0;
    long most = 0, max_iterations = 0;
    for (const auto& [count, times] : run.iterations) {
        if (times > most)
            most = times, typical = count;
        max_iterations = std::max<long>(max_iterations, count);
    }
    std::printf(
        "flip interval %.9f (closed form %.9f), %zu flips, worst relative error %.3e\n"
        "energy: max relative change %.3e, per period %s\n"
        "angular momentum: max relative change %.3e, per period %s\n"
        "|R^T R - I| %.3e; iterations: typical %d (%ld of %ld steps), max %ld\n",
        run.crossings[1] - run.crossings[0], interval, run.crossings.size(), worst,
        run.energy_max_change, rigid_test::join(run.energy_window).c_str(), run.momentum_max_change,
        rigid_test::join(run.momentum_window).c_str(), run.orthogonality, typical, most,
        5 * std::lround(2 * interval / 5e-4), max_iterations);

    // The paper's requirement on the tumbling period. A second-order method
    // errs by O(dt^2): measured 4.5e-10.
    EXPECT_LT(worst, 1e-4);
    // Energy is not an exact invariant of Omelyan's scheme; its O(dt^2) error
    // (8.3e-12 here, 3.3e-11 at dt = 1e-3) oscillates, largest in each flip.
    // The fixed point stopped at the default tolerance leaves ~1e-15 per step,
    // not time-reversible, which adds a drift of 2e-12 per period (see the
    // next test). The bound 1e-9 leaves a factor 50 over the measured 1.8e-11;
    // a first-order start or update (errors O(dt) ~ 5e-4) would break it.
    EXPECT_LT(run.energy_max_change, 1e-9);
    EXPECT_LT(run.energy_window.back() - run.energy_window.front(), 1e-10);
    // Space-frame angular momentum R J w at full steps: O(dt^2) from the
    // full-step extrapolation of w, measured 3.3e-10 (1.3e-9 at dt = 1e-3),
    // the same in every period. Bound: a factor 30.
    EXPECT_LT(run.momentum_max_change, 1e-8);
    EXPECT_LT(run.momentum_window.back(), 1.05 * run.momentum_window.front());
    EXPECT_EQ(run.not_converged, 0);
    EXPECT_LE(max_iterations, 10);
}

// Converged to rounding (tolerance 1e-15: 4 iterations a step instead of 3),
// the scheme is time-reversible and the energy error has no trend at all:
// the worst error of the last period is that of the first (measured 8.35e-12,
// 8.31e-12), where RK4's grows linearly, sixfold (quaternion_rk4_test).
TEST(OmelyanLeapfrog, TorqueFreeTopEnergyHasNoTrend) {
    double interval = 0;
    const rigid_test::TopRun run = run_dzhanibekov_top({{"tolerance", 1e-15}}, interval);
    std::printf("tolerance 1e-15: energy per period %s\nangular momentum per period %s\n",
                rigid_test::join(run.energy_window).c_str(),
                rigid_test::join(run.momentum_window).c_str());
    ASSERT_EQ(run.energy_window.size(), 5u);
    for (double e : run.energy_window)
        EXPECT_NEAR(e, run.energy_window.front(), 0.05 * run.energy_window.front());
    EXPECT_EQ(run.not_converged, 0);
}

// R stays a rotation over 1e6 steps of a tumbling body with no
// re-orthonormalisation: each Cayley factor is orthogonal to rounding, so the
// defect only accumulates rounding.
// Two cases: a tumbling body, and a steady spin about a principal axis, where
// every step applies the same rotation and any bias in its rounding adds up
// (R (I + D) instead of R + R D reaches 1.2e-10 here and fails).
TEST(OmelyanLeapfrog, OrientationStaysOrthogonalOverAMillionSteps) {
    for (const Eigen::Vector3d& w0 : {Eigen::Vector3d(0.4, -0.7, 1.1), Eigen::Vector3d(0, 0, 1)}) {
        auto integrator = make_integrator("omelyan_leapfrog");
        swell::RigidBodyState s = body(Eigen::Vector3d(1, 2, 3), rigid_test::tilted(), w0);
        const long steps = 1000000;
        double worst = 0;
        for (long n = 0; n < steps; ++n) {
            integrator->step(s, swell::RigidLoads{}, 1e-3, n == 0);
            if (n % 1000 == 999)
                worst = std::max(
                    worst, (s.orientation.transpose() * s.orientation - Eigen::Matrix3d::Identity())
                               .cwiseAbs()
                               .maxCoeff());
        }
        const double det = s.orientation.determinant();
        std::printf("w0 = (%g, %g, %g): max |R^T R - I| over 1e6 steps %.3e, det R - 1 = %.3e\n",
                    w0.x(), w0.y(), w0.z(), worst, det - 1);
        EXPECT_LT(worst, 1e-10);
        EXPECT_NEAR(det, 1.0, 1e-10);
    }
}

}  // namespace
