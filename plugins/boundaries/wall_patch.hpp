// Fixed boundary points on part of a face (plugin type "wall_patch"): rows of
// wall points outside a rectangle on the face, deep enough to cover the
// kernel's support, carrying a prescribed velocity in the SPH sums while they
// stay in place (docs/method.md, sections 6.5 and 8.1: the surfing channel's
// bottom for z < 0.56 only, moving at the wave's speed). The rectangle may
// reach past the domain along the face, e.g. under an inflow layer.
#pragma once

#include <optional>

#include "domain_face.hpp"

namespace swell::plugins {

class WallPatch final : public BoundaryCondition {
  public:
    static constexpr const char* type_name = "wall_patch";
    static constexpr const char* summary =
        "fixed wall points outside a rectangle on a face, with a prescribed velocity";
    static std::vector<ParameterSpec> parameters();
    WallPatch(const Parameters& parameters, const PluginContext& context);

    void setup(ParticleStore& particles, Domain& domain) override;

  private:
    DomainFace face_;
    std::optional<FacePatch> patch_;
    Eigen::Vector3d velocity_;
    double density_, mass_, spacing_;
    int layers_;
    std::string name_;  // of its wall in outputs: "boundaries_N"
};

}  // namespace swell::plugins
