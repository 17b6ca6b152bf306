#include "linear_equation_of_state.hpp"

#include <stdexcept>

namespace swell::plugins {

std::vector<ParameterSpec> LinearEquationOfState::parameters() {
    return {number("c").greater_than(0).unit_of("m/s").describe("numerical speed of sound")};
}

LinearEquationOfState::LinearEquationOfState(const Parameters& p, const PluginContext& context)
    : c_(p.number("c")), rho0_(context.rest_density) {
    if (!(rho0_ > 0))
        throw std::invalid_argument("needs the fluid's rest density (is /fluid missing?)");
}

void LinearEquationOfState::pressure(const double* density, double* pressure, std::size_t n) const {
    const double c2 = c_ * c_;
    for (std::size_t i = 0; i < n; ++i)
        pressure[i] = c2 * (density[i] - rho0_);
}

}  // namespace swell::plugins
