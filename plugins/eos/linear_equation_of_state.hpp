// The linear equation of state (plugin type "linear").
#pragma once

#include <swell/swell.hpp>

namespace swell::plugins {

// p = c^2 (rho - rho0): the Tait equation linearised about rho0.
class LinearEquationOfState final : public EquationOfState {
  public:
    static constexpr const char* type_name = "linear";
    static constexpr const char* summary = "linear equation p = c^2 (rho - rho0)";
    static std::vector<ParameterSpec> parameters();
    LinearEquationOfState(const Parameters& parameters, const PluginContext& context);

    void pressure(const double* density, double* pressure, std::size_t n) const override;
    double sound_speed() const override { return c_; }

  private:
    double c_, rho0_;
};

}  // namespace swell::plugins
