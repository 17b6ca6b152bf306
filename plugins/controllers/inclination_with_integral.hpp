// The paper's ODE inclination controller with integral action on theta~:
// the step, the report and the saved state shared by integral_inclination
// and lag_compensated_inclination, which differ only in how they choose
// their gains (constructors of the derived plugins).
#pragma once

#include "ode_inclination_controller.hpp"
#include "target_inclination_integrator.hpp"

namespace swell::plugins {

class InclinationWithIntegral : public Controller {
  public:
    std::vector<PointForce> update(const RigidBodyState& body, double time, double dt) override;
    std::map<std::string, double> report() const override;  // the inner's and target_theta
    Json save_state() const override;
    void restore_state(const Json& state) override;

  protected:
    InclinationWithIntegral(OdeInclinationController inner, TargetInclinationIntegrator integrator)
        : inner_(std::move(inner)), integrator_(std::move(integrator)) {}
    OdeInclinationController inner_;
    TargetInclinationIntegrator integrator_;
};

}  // namespace swell::plugins
