// The free boundary (plugin type "free"; docs/method.md, section 6.2): wherever nothing
// else holds the fluid in, it may leave. A fluid point outside the domain
// becomes a ghost with its velocity frozen and the rest density (so it still
// lends its neighbours support, at zero pressure); a ghost that comes back
// inside becomes fluid again; a ghost farther than `remove_beyond` smoothing
// lengths outside is removed. Periodic axes are never "outside".
#pragma once

#include "domain_face.hpp"

namespace swell::plugins {

class FreeBoundary final : public BoundaryCondition {
  public:
    static constexpr const char* type_name = "free";
    static constexpr const char* summary =
        "fluid that leaves the domain becomes ghosts, which come back or are removed";
    static std::vector<ParameterSpec> parameters();
    FreeBoundary(const Parameters& parameters, const PluginContext& context);

    void setup(ParticleStore& particles, Domain& domain) override;
    void before_forces(StepContext& context) override;
    bool opens_domain() const override { return true; }

  private:
    double rest_density_, removal_distance_, code_;
};

}  // namespace swell::plugins
