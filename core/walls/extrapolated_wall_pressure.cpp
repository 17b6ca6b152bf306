#include "walls/extrapolated_wall_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fluid/fluid_fields.hpp"

namespace swell {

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
    const EquationOfStateTable& eos = *eos_;
    const double p_rest = std::max(0.0, eos.lowest_pressure());  // an unwetted wall's: none below 0
    const double rho_rest = eos.density_for(p_rest);
    const double lowest = tension_ ? eos.lowest_pressure() : p_rest;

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
        p[i] = std::max(pressure, lowest);
        rho[i] = p[i] == p_rest ? rho_rest : eos.density_for(p[i]);
    }
}

}  // namespace swell
