// Periodic axes (plugin type "periodic"): points that leave through one face
// come back through the opposite one, and the neighbour search wraps around.
#pragma once

#include <array>

#include <swell/swell.hpp>

namespace swell::plugins {

class PeriodicBoundary final : public BoundaryCondition {
  public:
    static constexpr const char* type_name = "periodic";
    static constexpr const char* summary =
        "makes the chosen axes of the domain periodic; positions wrap, neighbours are found across";
    static std::vector<ParameterSpec> parameters();
    PeriodicBoundary(const Parameters& parameters, const PluginContext& context);

    void setup(ParticleStore& particles, Domain& domain) override;
    void after_integration(StepContext& context) override;

  private:
    std::array<bool, 3> axes_{false, false, false};
};

}  // namespace swell::plugins
