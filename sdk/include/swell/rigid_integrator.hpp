// Category "rigid_integrator": advances one rigid body by one step from the
// loads on it.
#pragma once

#include <Eigen/Core>

#include "swell/plugin_object.hpp"

namespace swell {

// A body's state. Velocities are held at half steps (leapfrog).
struct RigidBodyState {
    double mass = 0;
    Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();  // J_1, J_2, J_3 in the body frame
    Eigen::Vector3d position = Eigen::Vector3d::Zero();           // centre of mass X(t)
    Eigen::Vector3d velocity_half = Eigen::Vector3d::Zero();      // U(t - dt/2)
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();           // U(t)
    Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();    // R(t): body -> space
    Eigen::Vector3d angular_velocity_body_half =
        Eigen::Vector3d::Zero();                                 // w^(t - dt/2), body frame
    Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // omega(t), space frame
};

// Total force and torque about the centre of mass, in the space frame.
struct RigidLoads {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

struct RigidStepReport {
    int iterations = 0;  // fixed-point iterations used (0 when not iterative)
    bool converged = true;
};

class RigidIntegrator : public PluginObject {
  public:
    static constexpr const char* category_name = "rigid_integrator";
    ~RigidIntegrator() override;

    // Advances state from t to t + dt under loads evaluated at t. On the first
    // step (first == true) the half-step velocities are not yet set and the
    // integrator starts them itself.
    virtual RigidStepReport step(RigidBodyState& state, const RigidLoads& loads, double dt,
                                 bool first) = 0;
};

}  // namespace swell
