#include "fluid/leapfrog.hpp"

#include "fluid/fluid_fields.hpp"

namespace swell {

void leapfrog_step(ParticleStore& particles, double dt, bool first_step) {
    const int dim = particles.dimension();
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
    const VectorColumns x = particles.vector(field::position);
    const VectorColumns u = particles.vector(field::velocity);
    const VectorColumns u_half = particles.vector(field::velocity_half);
    const VectorColumns a = particles.vector(field::acceleration);
    double* rho = particles.scalar(field::density);
    double* rho_half = particles.scalar(field::density_half);
    const double* drho = particles.scalar(field::density_rate);
    const Kind* kind = particles.kind();
    // On the first step the half-step values do not exist yet: eq. (11) sets
    // u(-tau/2) = u(0) - a(0) tau/2, so the kick below starts from there.
    const double first_kick = first_step ? 0.5 : 1.0;

#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (kind[i] == Kind::Fluid) {
            for (int d = 0; d < dim; ++d) {
                const double start = first_step ? u.c[d][i] : u_half.c[d][i];
                const double half = start + first_kick * a.c[d][i] * dt;
                u_half.c[d][i] = half;
                x.c[d][i] += half * dt;
                u.c[d][i] = half + 0.5 * a.c[d][i] * dt;
            }
        }
        if (kind[i] == Kind::Fluid || kind[i] == Kind::Wall) {
            const double start = first_step ? rho[i] : rho_half[i];
            const double half = start + first_kick * drho[i] * dt;
            rho_half[i] = half;
            rho[i] = half + 0.5 * drho[i] * dt;
        }
    }
}

}  // namespace swell
