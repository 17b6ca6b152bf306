// Classical Runge-Kutta on a unit quaternion (plugin type "quaternion_rk4").
#pragma once

#include <swell/swell.hpp>

namespace swell::plugins {

// The fourth-order Runge-Kutta method on (X, U, q, w^): centre of mass,
// its velocity, the orientation as a quaternion q (R = R(q), dq/dt = q (0, w^)/2)
// and the body-frame angular velocity w^ (Euler's equations). The loads are
// held constant over the step at their values at t; the torque is constant in
// the space frame and turned into each stage's body frame. The quaternion is
// renormalised after every step. Not symplectic: an alternative to
// "omelyan_leapfrog" for comparison, with the same state so the core can use
// either.
//
// It keeps nothing between steps beyond RigidBodyState, so save_state /
// restore_state keep their defaults.
class QuaternionRungeKuttaIntegrator final : public RigidIntegrator {
  public:
    static constexpr const char* type_name = "quaternion_rk4";
    static constexpr const char* summary =
        "classical fourth-order Runge-Kutta on position, velocity, unit quaternion and body-frame "
        "angular velocity, loads constant over the step";
    static std::vector<ParameterSpec> parameters();
    QuaternionRungeKuttaIntegrator(const Parameters& parameters, const PluginContext& context);

    RigidStepReport step(RigidBodyState& state, const RigidLoads& loads, double dt,
                         bool first) override;
};

}  // namespace swell::plugins
