// Category "rigid_integrator": advances one rigid body by one time step from
// the loads on it.
//
// The core owns the body's points; the integrator owns only the body's state
// below. After step() the core moves the points with the new state:
//   r_i(t + tau) = X(t + tau) + R(t + tau) R(t)^T (r_i(t) - X(t))
//   u_i(t + tau) = U(t + tau) + omega(t + tau) x (r_i(t + tau) - X(t + tau))
// and gives the continuity equation the half-step point velocities
//   U(t + tau/2) + (R(t) w^(t + tau/2)) x (r_i(t) - X(t)).
#pragma once

#include <Eigen/Core>

#include "swell/plugin_object.hpp"

namespace swell {

// A body's state. Velocities are held at full and half steps (leapfrog).
// Frames: "space" is the scene's frame; "body" is the frame of the principal
// axes, in which the inertia tensor is diag(principal_inertia).
struct RigidBodyState {
    double mass = 0;                                              // M [kg]
    Eigen::Vector3d principal_inertia = Eigen::Vector3d::Ones();  // J_1, J_2, J_3 [kg m^2]
    Eigen::Vector3d position = Eigen::Vector3d::Zero();           // X(t), centre of mass, space
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();           // U(t), space
    Eigen::Vector3d velocity_half =
        Eigen::Vector3d::Zero();  // U(t - tau/2) before step(), U(t + tau/2) after
    Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();   // R(t): body -> space
    Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // omega(t), space
    Eigen::Vector3d angular_velocity_body_half =
        Eigen::Vector3d::Zero();  // w^(t - tau/2) before, w^(t + tau/2) after
};

// Total force and torque about the centre of mass at time t, space frame.
struct RigidLoads {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

struct RigidStepReport {
    int iterations = 0;     // fixed-point iterations used (0 when not iterative)
    bool converged = true;  // false: the integrator hit its iteration limit
};

class RigidIntegrator : public PluginObject {
  public:
    static constexpr const char* category_name = "rigid_integrator";
    ~RigidIntegrator() override;

    // Advances `state` from t to t + dt under `loads` evaluated at t. On the
    // first step (first == true) the half-step velocities are not set yet:
    // the integrator starts them from the full-step ones (as eq. 11 does for
    // the fluid). Must set every member of the state listed above.
    virtual RigidStepReport step(RigidBodyState& state, const RigidLoads& loads, double dt,
                                 bool first) = 0;
};

}  // namespace swell
