// A changing time step (/time/step_rule "cfl") and the rigid integrators: the
// core moves a body's half-step velocities to the step about to be taken
// (rigid/step_change.hpp), so that the leapfrog's kick is (tau' + tau)/2.
// Under a constant force a body then follows its parabola exactly whatever
// the steps; left at the old step's half-step it does not.
#include <gtest/gtest.h>

#include <vector>

#include "rigid/step_change.hpp"
#include "rigid_test_support.hpp"

namespace {

// Steps that change by up to a factor of four from one to the next.
const std::vector<double> uneven_steps = {1e-3, 3e-3, 0.5e-3, 2e-3, 2e-3, 0.7e-3, 4e-3, 1e-3};

// Runs the steps under a constant force and torque about the body's first
// principal axis; moves the half-step velocities between steps when asked.
swell::RigidBodyState run(bool move_half_steps, double& time) {
    auto integrator = rigid_test::make_integrator("omelyan_leapfrog");
    swell::RigidBodyState s = rigid_test::body(
        Eigen::Vector3d(1, 2, 3), Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.5, 0, 0), 2.0);
    s.velocity = Eigen::Vector3d(1, 0, -0.5);
    swell::RigidLoads loads;
    loads.force = Eigen::Vector3d(0.4, -19.6, 1.0);
    loads.torque = Eigen::Vector3d(0.3, 0, 0);
    time = 0;
    for (std::size_t k = 0; k < uneven_steps.size(); ++k) {
        if (k > 0 && move_half_steps)
            swell::move_half_step_velocities(s, loads, uneven_steps[k - 1], uneven_steps[k]);
        integrator->step(s, loads, uneven_steps[k], k == 0);
        time += uneven_steps[k];
    }
    return s;
}

}  // namespace

TEST(StepChange, ABodyUnderAConstantForceFollowsItsParabolaWhateverTheSteps) {
    double t = 0;
    const swell::RigidBodyState s = run(true, t);
    const Eigen::Vector3d a = Eigen::Vector3d(0.4, -19.6, 1.0) / 2.0;
    const Eigen::Vector3d x = Eigen::Vector3d(1, 0, -0.5) * t + 0.5 * a * t * t;
    EXPECT_LT((s.position - x).norm(), 1e-14) << s.position.transpose();
    // A torque along a principal axis, about which the body already turns:
    // w(t) = w0 + K/J t, and the half-step value is that at t - tau/2.
    const double last = uneven_steps.back();
    EXPECT_NEAR(s.angular_velocity_body_half.x(), 0.5 + 0.3 * (t - 0.5 * last), 1e-14);

    // Without the move, the kicks sum to the wrong velocity and the body leaves its parabola.
    double t_unmoved = 0;
    const swell::RigidBodyState unmoved = run(false, t_unmoved);
    EXPECT_GT((unmoved.position - x).norm(), 1e-6);
}
