// Fixed forces at the two contact points (plugin type "none"): T W and
// (1 - T) W with a constant T, for open-loop runs.
#pragma once

#include "surfer_feet.hpp"

namespace swell::plugins {

class FixedForceController final : public Controller {
  public:
    static constexpr const char* type_name = "none";
    static constexpr const char* summary =
        "no control: constant forces T W and (1 - T) W at the contact points";
    static std::vector<ParameterSpec> parameters();
    FixedForceController(const Parameters& p, const PluginContext& context);

    std::vector<PointForce> update(const RigidBodyState& body, double time, double dt) override;
    std::map<std::string, double> report() const override;

  private:
    SurferFeet feet_;
    double share_;
};

}  // namespace swell::plugins
