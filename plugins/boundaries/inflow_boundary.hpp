// Inflow through part of a face (plugin type "inflow"; docs/method.md, section 6.1):
// a layer of ghost points behind the face moves into the domain at the inflow
// velocity with the inflow density. A ghost that crosses the face becomes a
// fluid point; a new row of ghosts is added at the back whenever the layer has
// moved one spacing, so the layer never gets thinner than its initial depth
// less one spacing (the default depth covers the kernel's support after that).
#pragma once

#include <optional>

#include "domain_face.hpp"

namespace swell::plugins {

class InflowBoundary final : public BoundaryCondition {
  public:
    static constexpr const char* type_name = "inflow";
    static constexpr const char* summary =
        "fluid enters through a rectangle on a face, fed by a moving layer of ghost points";
    static std::vector<ParameterSpec> parameters();
    InflowBoundary(const Parameters& parameters, const PluginContext& context);

    void setup(ParticleStore& particles, Domain& domain) override;
    void before_forces(StepContext& context) override;
    void after_integration(StepContext& context) override;

    Json save_state() const override;
    void restore_state(const Json& state) override;

  private:
    DomainFace face_;
    std::optional<FacePatch> patch_;
    Eigen::Vector3d velocity_;
    double density_, mass_, spacing_, code_;
    int layers_;
    double rear_depth_ = 0;  // depth behind the face of the layer's last row [m]
};

}  // namespace swell::plugins
