// Omelyan's leapfrog for a rigid body (plugin type "omelyan_leapfrog").
#pragma once

#include <swell/swell.hpp>

namespace swell::plugins {

// The paper's rigid-body scheme (docs/method.md, sections 5.3-5.5): leapfrog for the centre
// of mass; for the rotation, the body-frame angular velocity at half steps
// from Omelyan's implicit midpoint form of Euler's equations, solved by fixed
// point iteration, and the orientation advanced by the Cayley map, which keeps
// R orthogonal without re-orthonormalisation.
//
// The integrator keeps nothing between steps beyond RigidBodyState (the
// half-step velocities live there), so save_state / restore_state keep their
// defaults: a checkpoint of the body's state is a checkpoint of the integrator.
class OmelyanLeapfrogIntegrator final : public RigidIntegrator {
  public:
    static constexpr const char* type_name = "omelyan_leapfrog";
    static constexpr const char* summary =
        "leapfrog for the centre of mass, Omelyan's fixed-point midpoint rule for the body-frame "
        "angular velocity, Cayley map for the orientation (the paper's scheme)";
    static std::vector<ParameterSpec> parameters();
    OmelyanLeapfrogIntegrator(const Parameters& parameters, const PluginContext& context);

    RigidStepReport step(RigidBodyState& state, const RigidLoads& loads, double dt,
                         bool first) override;

  private:
    double tolerance_;
    int max_iterations_;
};

}  // namespace swell::plugins
