// The Tait equation of state (plugin type "tait").
#pragma once

#include <swell/swell.hpp>

namespace swell::plugins {

// p = c^2 rho0 / gamma ((rho/rho0)^gamma - 1)   (Tait / Cole; paper section 3.2)
class TaitEquationOfState final : public EquationOfState {
  public:
    static constexpr const char* type_name = "tait";
    static constexpr const char* summary =
        "Tait equation p = c^2 rho0/gamma ((rho/rho0)^gamma - 1); rho0 is /fluid/rest_density";
    static std::vector<ParameterSpec> parameters();
    TaitEquationOfState(const Parameters& parameters, const PluginContext& context);

    void pressure(const double* density, double* pressure, std::size_t n) const override;
    double sound_speed() const override { return c_; }

  private:
    double c_, gamma_, rho0_, b_;  // b = c^2 rho0 / gamma
    bool integer_gamma_;
};

}  // namespace swell::plugins
