#include "tait_equation_of_state.hpp"

#include <cmath>
#include <stdexcept>

namespace swell::plugins {

std::vector<ParameterSpec> TaitEquationOfState::parameters() {
    return {
        number("c").greater_than(0).unit_of("m/s").describe(
            "numerical speed of sound; about 10x the fastest flow keeps density within 1%"),
        number("gamma").default_value(7.0).at_least(1.0).at_most(20.0).describe(
            "exponent (7 for water)"),
    };
}

TaitEquationOfState::TaitEquationOfState(const Parameters& p, const PluginContext& context)
    : c_(p.number("c")), gamma_(p.number("gamma")), rho0_(context.rest_density) {
    if (!(rho0_ > 0))
        throw std::invalid_argument("needs the fluid's rest density (is /fluid missing?)");
    b_ = c_ * c_ * rho0_ / gamma_;
    integer_gamma_ = gamma_ == 7.0;
}

void TaitEquationOfState::pressure(const double* density, double* pressure, std::size_t n) const {
    const double inverse_rho0 = 1.0 / rho0_;
    if (integer_gamma_) {
        // gamma = 7 by multiplication: std::pow is several times slower and this runs every step.
        for (std::size_t i = 0; i < n; ++i) {
            const double r = density[i] * inverse_rho0, r2 = r * r, r4 = r2 * r2;
            pressure[i] = b_ * (r4 * r2 * r - 1.0);
        }
        return;
    }
    for (std::size_t i = 0; i < n; ++i)
        pressure[i] = b_ * (std::pow(density[i] * inverse_rho0, gamma_) - 1.0);
}

}  // namespace swell::plugins
