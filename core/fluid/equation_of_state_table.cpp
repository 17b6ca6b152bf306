#include "fluid/equation_of_state_table.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace swell {

namespace {
constexpr int samples = 1 << 16;
}  // namespace

std::vector<double> EquationOfStateTable::sample_densities(double rest_density, double lowest,
                                                           double highest) {
    std::vector<double> rho(samples);
    const double step = (highest - lowest) * rest_density / (samples - 1);
    for (int k = 0; k < samples; ++k)
        rho[static_cast<std::size_t>(k)] = lowest * rest_density + k * step;
    return rho;
}

EquationOfStateTable::EquationOfStateTable(const std::vector<double>& densities,
                                           const std::vector<double>& pressures)
    : rho_lowest_(densities.front()), drho_(densities[1] - densities[0]), pressure_(pressures) {
    for (std::size_t k = 1; k < pressure_.size(); ++k)
        if (!(pressure_[k] > pressure_[k - 1]))
            throw std::invalid_argument(
                "the core needs a pressure that grows with density (extrapolated walls, density "
                "diffusion); the equation of state gives p(" +
                std::to_string(densities[k]) + ") = " + std::to_string(pressure_[k]) +
                " Pa after p(" + std::to_string(densities[k - 1]) +
                ") = " + std::to_string(pressure_[k - 1]) + " Pa");
}

double EquationOfStateTable::density_for(double p) const {
    if (!(p > pressure_.front()))  // NaN too: the health check reports the point
        return rho_lowest_;
    if (p >= pressure_.back())
        return rho_lowest_ + static_cast<double>(pressure_.size() - 1) * drho_;
    const auto above = std::upper_bound(pressure_.begin(), pressure_.end(), p);
    const std::size_t k = static_cast<std::size_t>(above - pressure_.begin()) - 1;
    const double t = (p - pressure_[k]) / (pressure_[k + 1] - pressure_[k]);
    return rho_lowest_ + (static_cast<double>(k) + t) * drho_;
}

double EquationOfStateTable::slope_at(double rho) const {
    const double x = (rho - rho_lowest_) / drho_;
    const std::size_t last = pressure_.size() - 2;
    // The interval holding rho; NaN takes the first (the health check reports the point).
    const std::size_t k = !(x > 0)                         ? 0
                          : x >= static_cast<double>(last) ? last
                                                           : static_cast<std::size_t>(x);
    return (pressure_[k + 1] - pressure_[k]) / drho_;
}

}  // namespace swell
