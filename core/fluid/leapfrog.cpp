#include "fluid/leapfrog.hpp"

#include "fluid/fluid_fields.hpp"

namespace swell {

void kick(ParticleStore& particles, double previous_dt, double dt, bool first_step) {
    const int dim = particles.dimension();
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
    const VectorColumns u = particles.vector(field::velocity);
    const VectorColumns u_half = particles.vector(field::velocity_half);
    const VectorColumns a = particles.vector(field::acceleration);
    const Kind* kind = particles.kind();
    // Eq. (11): u(-tau/2) = u(0) - a(0) tau/2, so the first kick is half a step
    // from u(0); later ones (tau' + tau)/2, which is tau itself for a fixed step.
    // (Halving is exact, so a fixed step's results are as they were.)
    const double kick_dt = first_step ? 0.5 * dt : 0.5 * (previous_dt + dt);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (kind[i] != Kind::Fluid)
            continue;
        for (int d = 0; d < dim; ++d)
            u_half.c[d][i] = (first_step ? u.c[d][i] : u_half.c[d][i]) + a.c[d][i] * kick_dt;
    }
}

void drift(ParticleStore& particles, double dt) {
    const int dim = particles.dimension();
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
    const VectorColumns x = particles.vector(field::position);
    const VectorColumns u = particles.vector(field::velocity);
    const VectorColumns u_half = particles.vector(field::velocity_half);
    const VectorColumns a = particles.vector(field::acceleration);
    double* rho = particles.scalar(field::density);
    const double* drho = particles.scalar(field::density_rate);
    const Kind* kind = particles.kind();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (kind[i] == Kind::Fluid) {
            for (int d = 0; d < dim; ++d) {
                x.c[d][i] += u_half.c[d][i] * dt;
                u.c[d][i] = u_half.c[d][i] + 0.5 * a.c[d][i] * dt;
            }
        } else if (kind[i] == Kind::Ghost) {  // frozen velocity, density as set
            for (int d = 0; d < dim; ++d)
                x.c[d][i] += u_half.c[d][i] * dt;
        }
        if (kind[i] == Kind::Fluid || kind[i] == Kind::Wall)
            rho[i] += drho[i] * dt;
    }
}

}  // namespace swell
