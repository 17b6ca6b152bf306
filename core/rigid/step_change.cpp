#include "rigid/step_change.hpp"

#include <Eigen/Geometry>

namespace swell {

void move_half_step_velocities(RigidBodyState& s, const RigidLoads& loads, double previous_dt,
                               double dt) {
    const double shift = 0.5 * (previous_dt - dt);
    s.velocity_half += shift * loads.force / s.mass;
    // Euler's equations in the body frame at w(t): dw_a/dt = (K_a + ((J w) x w)_a) / J_a.
    const Eigen::Vector3d& J = s.principal_inertia;
    const Eigen::Vector3d w = s.orientation.transpose() * s.angular_velocity;
    const Eigen::Vector3d K = s.orientation.transpose() * loads.torque;
    s.angular_velocity_body_half += shift * (K + J.cwiseProduct(w).cross(w)).cwiseQuotient(J);
}

}  // namespace swell
