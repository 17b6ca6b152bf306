#include "fluid/fluid_rates.hpp"

#include "fluid/fluid_fields.hpp"

namespace swell {

void update_pressure(ParticleStore& particles, const EquationOfState& eos) {
    eos.pressure(particles.scalar(field::density), particles.scalar(field::pressure),
                 particles.size());
}

void compute_fluid_rates(ParticleStore& particles, const CellList& cells, const KernelTable& kernel,
                         const Eigen::Vector3d& gravity) {
    const int dim = particles.dimension();
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
    const ConstVectorColumns x = std::as_const(particles).vector(field::position);
    const ConstVectorColumns u = std::as_const(particles).vector(field::velocity);
    const VectorColumns a = particles.vector(field::acceleration);
    const double* rho = particles.scalar(field::density);
    const double* p = particles.scalar(field::pressure);
    const double* m = particles.scalar(field::mass);
    double* drho = particles.scalar(field::density_rate);
    const Kind* kind = particles.kind();

#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const bool is_fluid = kind[i] == Kind::Fluid;
        if (!is_fluid && kind[i] != Kind::Wall)
            continue;
        const double ui = u.c[0][i], vi = u.c[1][i], wi = dim == 3 ? u.c[2][i] : 0.0;
        const double pi_over_rho2 = p[i] / (rho[i] * rho[i]);
        double continuity = 0, ax = 0, ay = 0, az = 0;
        cells.for_each_neighbour(static_cast<std::size_t>(i), x,
                                 [&](std::uint32_t j, double dx, double dy, double dz, double r) {
                                     double w, f;
                                     kernel.evaluate(r, w, f);
                                     const double gx = f * dx, gy = f * dy, gz = f * dz;
                                     const double du = ui - u.c[0][j], dv = vi - u.c[1][j];
                                     const double dw = dim == 3 ? wi - u.c[2][j] : 0.0;
                                     continuity += m[j] / rho[j] * (du * gx + dv * gy + dw * gz);
                                     const double s =
                                         m[j] * (pi_over_rho2 + p[j] / (rho[j] * rho[j]));
                                     ax -= s * gx;
                                     ay -= s * gy;
                                     az -= s * gz;
                                 });
        drho[i] = rho[i] * continuity;
        if (is_fluid) {
            a.c[0][i] = ax + gravity[0];
            a.c[1][i] = ay + gravity[1];
            if (dim == 3)
                a.c[2][i] = az + gravity[2];
        } else {
            for (int d = 0; d < dim; ++d)
                a.c[d][i] = 0;
        }
    }
}

}  // namespace swell
