// The equation of state plugin sampled once over the health check's density
// band, for what the core needs of it besides p(rho), which a plugin need not
// provide: its inverse (the density of a wall point whose pressure is
// extrapolated, walls/extrapolated_wall_pressure.hpp) and its slope
// dp/drho = c^2 at any density (the hydrostatic density difference of
// Fourtakas's density diffusion, fluid/fluid_rates.hpp). Works for any
// plugin whose pressure grows with density.
#pragma once

#include <vector>

namespace swell {

class EquationOfStateTable {
  public:
    EquationOfStateTable() = default;
    // The densities at which to sample: [lowest, highest] x rest_density,
    // 1.5e-5 of rho0 apart for the default band [0.5, 1.5], so that linear
    // interpolation is exact to rounding for a law as stiff as Tait's.
    static std::vector<double> sample_densities(double rest_density, double lowest, double highest);
    // From the pressures at those densities; throws std::invalid_argument
    // naming the first sample where the pressure does not grow with density.
    EquationOfStateTable(const std::vector<double>& densities,
                         const std::vector<double>& pressures);

    bool empty() const { return pressure_.empty(); }
    double lowest_pressure() const { return pressure_.front(); }
    // The density whose pressure is p (clamped to the table's range).
    double density_for(double p) const;
    // dp/drho at rho (the sound speed squared), from the samples around it.
    double slope_at(double rho) const;

  private:
    double rho_lowest_ = 0, drho_ = 0;  // the samples' densities
    std::vector<double> pressure_;      // p(rho_lowest_ + k drho_), increasing
};

}  // namespace swell
