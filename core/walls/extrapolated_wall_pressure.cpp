#include "walls/extrapolated_wall_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fluid/fluid_fields.hpp"

namespace swell {

namespace {
// Samples of the equation of state: 1e-5 of rho0 apart over the health
// check's band, so that linear interpolation of its inverse is exact to
// rounding for any smooth stiff law (Tait's curvature is 42 p0 / rho0^2).
constexpr int samples = 1 << 16;
}  // namespace

std::vector<double> ExtrapolatedWallPressure::sample_densities(double rest_density, double lowest,
                                                               double highest) {
    std::vector<double> rho(samples);
    const double step = (highest - lowest) * rest_density / (samples - 1);
    for (int k = 0; k < samples; ++k)
        rho[static_cast<std::size_t>(k)] = lowest * rest_density + k * step;
    return rho;
}

ExtrapolatedWallPressure::ExtrapolatedWallPressure(const std::vector<double>& densities,
                                                   const std::vector<double>& pressures)
    : rho_lowest_(densities.front()), drho_(densities[1] - densities[0]), pressure_(pressures) {
    for (std::size_t k = 1; k < pressure_.size(); ++k)
        if (!(pressure_[k] > pressure_[k - 1]))
            throw std::invalid_argument(
                "extrapolated walls need a pressure that grows with density; the equation of "
                "state gives p(" +
                std::to_string(densities[k]) + ") = " + std::to_string(pressure_[k]) +
                " Pa after p(" + std::to_string(densities[k - 1]) +
                ") = " + std::to_string(pressure_[k - 1]) + " Pa");
}

double ExtrapolatedWallPressure::density_for(double p) const {
    if (p <= pressure_.front())
        return rho_lowest_;
    if (p >= pressure_.back())
        return rho_lowest_ + static_cast<double>(pressure_.size() - 1) * drho_;
    const auto above = std::upper_bound(pressure_.begin(), pressure_.end(), p);
    const std::size_t k = static_cast<std::size_t>(above - pressure_.begin()) - 1;
    const double t = (p - pressure_[k]) / (pressure_[k + 1] - pressure_[k]);
    return rho_lowest_ + (static_cast<double>(k) + t) * drho_;
}

void ExtrapolatedWallPressure::apply(ParticleStore& particles, const NeighbourList& neighbours,
                                     const KernelTable& kernel,
                                     const Eigen::Vector3d& gravity) const {
    const int dim = particles.dimension();
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
    const ConstVectorColumns x = std::as_const(particles).vector(field::position);
    double* rho = particles.scalar(field::density);
    double* p = particles.scalar(field::pressure);
    const Kind* kind = particles.kind();
    const MinimumImage image = neighbours.image();
    const double gx = gravity[0], gy = gravity[1], gz = gravity[2];
    const double p_rest = std::max(0.0, pressure_[0]);  // of an unwetted wall: none below zero
    const double rho_rest = density_for(p_rest);

    // A wall reads only fluid points, so the walls can be written as they go.
#pragma omp parallel for schedule(dynamic, 64)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (kind[i] != Kind::Wall)
            continue;
        const double xi = x.c[0][i], yi = x.c[1][i], zi = dim == 3 ? x.c[2][i] : 0.0;
        double sum_w = 0, sum_pw = 0, sum_rho_r_w = 0;
        const auto* end = neighbours.end(static_cast<std::size_t>(i));
        for (const auto* it = neighbours.begin(static_cast<std::size_t>(i)); it != end; ++it) {
            const std::uint32_t j = *it;
            if (kind[j] != Kind::Fluid)
                continue;
            double dx = xi - x.c[0][j], dy = yi - x.c[1][j];
            double dz = dim == 3 ? zi - x.c[2][j] : 0.0;
            image.apply(dx, dy, dz);
            double w, f;
            kernel.evaluate(std::sqrt(dx * dx + dy * dy + dz * dz), w, f);
            sum_w += w;
            sum_pw += p[j] * w;
            sum_rho_r_w += rho[j] * (gx * dx + gy * dy + gz * dz) * w;
        }
        const double pressure = sum_w > 0 ? (sum_pw + sum_rho_r_w) / sum_w : p_rest;
        p[i] = std::max(pressure, p_rest);
        rho[i] = p[i] == p_rest ? rho_rest : density_for(p[i]);
    }
}

}  // namespace swell
