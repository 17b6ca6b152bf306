// A drain (plugin type "drain"): the fluid that enters a box leaves the
// scene, as at a flume's tailgate or a pump's intake. In the surfing
// channel a box over the water behind the jump holds the level there, and a
// jump on an adverse slope stands where its conjugate depth meets that level:
// the steady wave the paper's set-up lacks (docs/method.md, section 8.5).
#pragma once

#include "domain_face.hpp"

namespace swell::plugins {

class DrainBoundary final : public BoundaryCondition {
  public:
    static constexpr const char* type_name = "drain";
    static constexpr const char* summary =
        "fluid points that enter a box are removed (a tailgate holding a level)";
    static std::vector<ParameterSpec> parameters();
    DrainBoundary(const Parameters& parameters, const PluginContext& context);

    void setup(ParticleStore& particles, Domain& domain) override;
    void before_forces(StepContext& context) override;

  private:
    Eigen::Vector3d min_, max_;
    double code_;
};

}  // namespace swell::plugins
