#include "fluid/fluid_rates.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "fluid/fluid_fields.hpp"

namespace swell {

void update_pressure(ParticleStore& particles, const EquationOfState& eos) {
    eos.pressure(particles.scalar(field::density), particles.scalar(field::pressure),
                 particles.size());
}

namespace {

// The pair loop of pass 1, compiled for each dimension and with and without
// the viscosity term, so that a scene pays in the hot loop only for what it uses.
template <int Dimension, bool with_viscosity>
void accelerations(ParticleStore& particles, const NeighbourList& neighbours,
                   const KernelTable& kernel, const Eigen::Vector3d& gravity,
                   const ArtificialViscosity& viscosity, const double* p_over_rho2,
                   double* factor_out) {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
    const ConstVectorColumns x = std::as_const(particles).vector(field::position);
    const ConstVectorColumns u = std::as_const(particles).vector(field::velocity);
    const VectorColumns a = particles.vector(field::acceleration);
    const double* rho = particles.scalar(field::density);
    const double* m = particles.scalar(field::mass);
    const Kind* kind = particles.kind();
    const MinimumImage image = neighbours.image();
    const double two_alpha_c_h = 2 * viscosity.alpha * viscosity.sound_speed * viscosity.h;
    const double eta2 = 0.01 * viscosity.h * viscosity.h;

#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (kind[i] != Kind::Fluid) {
            for (int d = 0; d < Dimension; ++d)
                a.c[d][i] = 0;
            continue;
        }
        const double xi = x.c[0][i], yi = x.c[1][i], zi = Dimension == 3 ? x.c[2][i] : 0.0;
        const double ui = u.c[0][i], vi = u.c[1][i], wi = Dimension == 3 ? u.c[2][i] : 0.0;
        const double pi_over_rho2 = p_over_rho2[i];
        const double rho_i = rho[i];
        double ax = 0, ay = 0, az = 0;
        const std::uint32_t* list = neighbours.begin(static_cast<std::size_t>(i));
        const std::ptrdiff_t count = neighbours.end(static_cast<std::size_t>(i)) - list;
        double* factor = factor_out + neighbours.first_pair(static_cast<std::size_t>(i));
        // Vectorised across neighbours (gathers); the sums are then formed in
        // a fixed order of lanes, the same for any number of threads.
#pragma omp simd reduction(+ : ax, ay, az)
        for (std::ptrdiff_t k = 0; k < count; ++k) {
            const std::uint32_t j = list[k];
            double dx = xi - x.c[0][j], dy = yi - x.c[1][j];
            double dz = Dimension == 3 ? zi - x.c[2][j] : 0.0;
            image.apply(dx, dy, dz);
            const double r2 = dx * dx + dy * dy + dz * dz;
            const double f = kernel.gradient_factor_within(std::sqrt(r2));
            factor[k] = f;  // continuity reads it (the positions do not move in between)
            double s = pi_over_rho2 + p_over_rho2[j];
            if constexpr (with_viscosity) {
                const double dot = (ui - u.c[0][j]) * dx + (vi - u.c[1][j]) * dy +
                                   (Dimension == 3 ? (wi - u.c[2][j]) * dz : 0.0);
                // Pi_ij = -alpha c h mu_ij / rho_ij in one division; approaching pairs only.
                const double approaching = dot < 0 ? dot : 0.0;
                s -= two_alpha_c_h * approaching / ((r2 + eta2) * (rho_i + rho[j]));
            }
            s *= m[j] * f;
            ax -= s * dx;
            ay -= s * dy;
            az -= s * dz;
        }
        a.c[0][i] = ax + gravity[0];
        a.c[1][i] = ay + gravity[1];
        if constexpr (Dimension == 3)
            a.c[2][i] = az + gravity[2];
    }
}

// One point's continuity sum, sum_j m_j/rho_j (u_i - u_j) . grad_i W_ij, with
// F(r_ij) either taken from the forces pass (a fluid point's row) or
// evaluated here (a wall's row, which the forces pass does not visit).
template <int Dimension, bool factor_given>
double continuity_sum(std::size_t i, const NeighbourList& neighbours, const KernelTable& kernel,
                      const ConstVectorColumns& x, const ConstVectorColumns& u,
                      const double* m_over_rho, const double* given) {
    const MinimumImage image = neighbours.image();  // a copy: no aliasing with the sums
    const double xi = x.c[0][i], yi = x.c[1][i], zi = Dimension == 3 ? x.c[2][i] : 0.0;
    const double ui = u.c[0][i], vi = u.c[1][i], wi = Dimension == 3 ? u.c[2][i] : 0.0;
    double sum = 0;
    const std::uint32_t* list = neighbours.begin(i);
    const std::ptrdiff_t count = neighbours.end(i) - list;
    const double* factor = factor_given ? given + neighbours.first_pair(i) : nullptr;
#pragma omp simd reduction(+ : sum)
    for (std::ptrdiff_t k = 0; k < count; ++k) {
        const std::uint32_t j = list[k];
        double dx = xi - x.c[0][j], dy = yi - x.c[1][j];
        double dz = Dimension == 3 ? zi - x.c[2][j] : 0.0;
        image.apply(dx, dy, dz);
        double f;
        if constexpr (factor_given)
            f = factor[k];
        else
            f = kernel.gradient_factor_within(std::sqrt(dx * dx + dy * dy + dz * dz));
        double dot = (ui - u.c[0][j]) * dx + (vi - u.c[1][j]) * dy;
        if constexpr (Dimension == 3)
            dot += (wi - u.c[2][j]) * dz;
        sum += m_over_rho[j] * f * dot;
    }
    return sum;
}

template <int Dimension>
void density_rates(ParticleStore& particles, const NeighbourList& neighbours,
                   const KernelTable& kernel, bool walls_by_continuity, const double* m_over_rho,
                   const double* fluid_factors) {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
    const ConstVectorColumns x = std::as_const(particles).vector(field::position);
    const ConstVectorColumns u = std::as_const(particles).vector(field::velocity_half);
    const double* rho = particles.scalar(field::density);
    double* drho = particles.scalar(field::density_rate);
    const Kind* kind = particles.kind();

#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const std::size_t p = static_cast<std::size_t>(i);
        if (kind[i] == Kind::Fluid)
            drho[i] = rho[i] * continuity_sum<Dimension, true>(p, neighbours, kernel, x, u,
                                                               m_over_rho, fluid_factors);
        else if (kind[i] == Kind::Wall && walls_by_continuity)
            drho[i] = rho[i] * continuity_sum<Dimension, false>(p, neighbours, kernel, x, u,
                                                                m_over_rho, nullptr);
        else
            drho[i] = 0;
    }
}

// out[i] = factor(i) for every point, into a buffer kept between steps.
template <class Factor>
double* per_point(std::vector<double>& out, std::size_t n, Factor factor) {
    out.resize(n);
    double* o = out.data();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i)
        o[i] = factor(i);
    return o;
}

}  // namespace

void compute_accelerations(ParticleStore& particles, const NeighbourList& neighbours,
                           const KernelTable& kernel, const Eigen::Vector3d& gravity,
                           const ArtificialViscosity& viscosity, PairTerms& terms) {
    const double* rho = particles.scalar(field::density);
    const double* p = particles.scalar(field::pressure);
    const double* q = per_point(terms.pressure_over_density2, particles.size(),
                                [&](std::ptrdiff_t i) { return p[i] / (rho[i] * rho[i]); });

    terms.gradient_factor.resize(neighbours.pair_count());
    double* f = terms.gradient_factor.data();
    const bool viscous = viscosity.alpha > 0;
    if (particles.dimension() == 3) {
        if (viscous)
            accelerations<3, true>(particles, neighbours, kernel, gravity, viscosity, q, f);
        else
            accelerations<3, false>(particles, neighbours, kernel, gravity, viscosity, q, f);
    } else {
        if (viscous)
            accelerations<2, true>(particles, neighbours, kernel, gravity, viscosity, q, f);
        else
            accelerations<2, false>(particles, neighbours, kernel, gravity, viscosity, q, f);
    }
}

void compute_density_rates(ParticleStore& particles, const NeighbourList& neighbours,
                           const KernelTable& kernel, bool walls_by_continuity, PairTerms& terms) {
    const double* rho = particles.scalar(field::density);
    const double* m = particles.scalar(field::mass);
    const double* v = per_point(terms.mass_over_density, particles.size(),
                                [&](std::ptrdiff_t i) { return m[i] / rho[i]; });

    // The fluid rows' F(r) from the forces pass of this step, over this neighbour list.
    if (terms.gradient_factor.size() != neighbours.pair_count())
        throw std::logic_error("compute_density_rates before compute_accelerations");
    const double* f = terms.gradient_factor.data();
    if (particles.dimension() == 3)
        density_rates<3>(particles, neighbours, kernel, walls_by_continuity, v, f);
    else
        density_rates<2>(particles, neighbours, kernel, walls_by_continuity, v, f);
}

}  // namespace swell
