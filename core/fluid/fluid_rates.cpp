#include "fluid/fluid_rates.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "fluid/fluid_fields.hpp"

namespace swell {

void update_pressure(ParticleStore& particles, const EquationOfState& eos) {
    eos.pressure(particles.scalar(field::density), particles.scalar(field::pressure),
                 particles.size());
}

namespace {

// The lanes of one vector register of Real, the simdlen of the pair loops.
// Left to itself GCC vectorises them by their narrowest type, the 32-bit
// neighbour index: 16 lanes, so a double loop works on pairs of registers,
// runs out of registers, and leaves up to 15 pairs of a row (rows here are
// 25-40 long) to scalar code. One register's worth took 12% off the forces
// pass and 14% off continuity (docs/performance.md, item 12).
#if defined(__AVX512F__)
constexpr int vector_bytes = 64;
#elif defined(__AVX__)
constexpr int vector_bytes = 32;
#else
constexpr int vector_bytes = 16;
#endif
template <class Real>
constexpr int lanes_of = vector_bytes / static_cast<int>(sizeof(Real));

// A neighbour's index as the gathers take it: in single precision signed
// 32-bit, so that one instruction gathers 16 floats (64-bit indices hold 8);
// compute_accelerations checks that the points fit.
template <class Real>
using GatherIndex = std::conditional_t<std::is_same_v<Real, float>, std::int32_t, std::uint32_t>;

// A signed integer as wide as Real, for the bits of a non-negative Real.
template <class Real>
using RateBits = std::conditional_t<std::is_same_v<Real, float>, std::int32_t, std::int64_t>;

// What the forces pass reads for every neighbour j, in the precision of its sums.
template <class Real>
struct ForceArrays {
    const Real *x[3], *u[3], *rho, *m, *p_over_rho2;
};

// What continuity reads (u the half-step velocities; rho and fluid, 1 for a
// fluid point and 0 otherwise, only with density diffusion).
template <class Real>
struct ContinuityArrays {
    const Real *x[3], *u[3], *m_over_rho;
    const Real *rho = nullptr, *fluid = nullptr, *k = nullptr;  // k: Fourtakas's rho / c^2
};

// Density diffusion in the continuity loop: none, or one of the two forms
// (a template argument: a scene pays in the loop only for what it names).
enum class Diffusion { none, molteni, fourtakas };

// Its constants in the precision of the sums: 2 delta h c0, and g for
// Fourtakas's hydrostatic part.
template <class Real>
struct DiffusionConstants {
    Real two_delta_h_c = 0;
    Real g[3] = {0, 0, 0};
};
template <class Real>
DiffusionConstants<Real> constants_of(const DensityDiffusion& d) {
    DiffusionConstants<Real> k;
    k.two_delta_h_c = static_cast<Real>(2 * d.delta * d.h * d.sound_speed);
    for (int a = 0; a < 3; ++a)
        k.g[a] = static_cast<Real>(d.gravity[a]);
    return k;
}

// The dissipative terms of the forces pass: Monaghan's artificial viscosity,
// the Riemann solver's (ArtificialViscosity::riemann_eta), both or neither.
enum class Dissipation { none, monaghan, riemann, both };
constexpr bool has_monaghan(Dissipation d) {
    return d == Dissipation::monaghan || d == Dissipation::both;
}
constexpr bool has_riemann(Dissipation d) {
    return d == Dissipation::riemann || d == Dissipation::both;
}

// The pair loop of pass 1, compiled for each dimension, with and without the
// dissipative terms and the separation rate the CFL step needs (a scene pays
// in the hot loop only for what it uses), and in each precision of the sums.
// Returns max_ij u_ij.r_ij / (r_ij^2 + eta^2) over the fluid rows when
// measured, 0 otherwise.
template <int Dimension, Dissipation dissipation, bool measure_rate, class Real>
double accelerations(ParticleStore& particles, const NeighbourList& neighbours,
                     const KernelTable& kernel, const Eigen::Vector3d& gravity,
                     const ArtificialViscosity& viscosity, const ForceArrays<Real>& in,
                     Real* factor_out) {
    constexpr bool with_viscosity = has_monaghan(dissipation);
    constexpr bool with_riemann = has_riemann(dissipation);
    constexpr bool with_density = with_viscosity || with_riemann;
    constexpr bool with_velocities = with_density || measure_rate;
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
    const VectorColumns a = particles.vector(field::acceleration);
    const Kind* kind = particles.kind();
    const MinimumImageOf<Real> image = neighbours.image().template in<Real>();
    constexpr int lanes = lanes_of<Real>;
    const Real two_alpha_c_h =
        static_cast<Real>(2 * viscosity.alpha * viscosity.sound_speed * viscosity.h);
    const Real eta2 = static_cast<Real>(0.01 * viscosity.h * viscosity.h);
    const Real riemann_eta = static_cast<Real>(viscosity.riemann_eta);
    const Real c0 = static_cast<Real>(viscosity.sound_speed);
    const Real *x0 = in.x[0], *x1 = in.x[1], *x2 = in.x[2];
    const Real *u0 = in.u[0], *u1 = in.u[1], *u2 = in.u[2];
    const Real *rho = in.rho, *m = in.m, *p_over_rho2 = in.p_over_rho2;
    const KernelTable::GradientFactor<Real> gradient_factor = kernel.gradient_factor<Real>();
    Real largest_rate = 0;

#pragma omp parallel for schedule(dynamic, 256) reduction(max : largest_rate)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (kind[i] != Kind::Fluid) {
            for (int d = 0; d < Dimension; ++d)
                a.c[d][i] = 0;
            continue;
        }
        const Real xi = x0[i], yi = x1[i], zi = Dimension == 3 ? x2[i] : Real(0);
        const Real ui = with_velocities ? u0[i] : Real(0), vi = with_velocities ? u1[i] : Real(0);
        const Real wi = with_velocities && Dimension == 3 ? u2[i] : Real(0);
        const Real pi_over_rho2 = p_over_rho2[i];
        const Real rho_i = with_density ? rho[i] : Real(0);
        Real ax = 0, ay = 0, az = 0;
        // The largest separation rate as the bits of a non-negative float,
        // whose order is the integer order: an integer max reduction, which
        // both GCC and Clang vectorise (Clang does not vectorise a floating
        // max without -ffinite-math-only).
        RateBits<Real> rate = 0;
        const std::uint32_t* list = neighbours.begin(static_cast<std::size_t>(i));
        const std::ptrdiff_t count = neighbours.end(static_cast<std::size_t>(i)) - list;
        Real* factor = factor_out + neighbours.first_pair(static_cast<std::size_t>(i));
        // Vectorised across neighbours (gathers); the sums are then formed in
        // a fixed order of lanes, the same for any number of threads.
#pragma omp simd simdlen(lanes) reduction(+ : ax, ay, az) reduction(max : rate)
        for (std::ptrdiff_t k = 0; k < count; ++k) {
            const GatherIndex<Real> j = static_cast<GatherIndex<Real>>(list[k]);
            Real dx = xi - x0[j], dy = yi - x1[j];
            Real dz = Dimension == 3 ? zi - x2[j] : Real(0);
            image.apply(dx, dy, dz);
            const Real r2 = dx * dx + dy * dy + dz * dz;
            const Real r = std::sqrt(r2);
            const Real f = gradient_factor(r);
            factor[k] = f;  // continuity reads it (the positions do not move in between)
            Real s = pi_over_rho2 + p_over_rho2[j];
            const Real dot = with_velocities ? (ui - u0[j]) * dx + (vi - u1[j]) * dy +
                                                   (Dimension == 3 ? (wi - u2[j]) * dz : Real(0))
                                             : Real(0);
            if constexpr (measure_rate) {
                const Real separating = dot / (r2 + eta2);
                const RateBits<Real> bits = std::bit_cast<RateBits<Real>>(
                    separating > Real(0) ? separating : Real(0));  // NaN -> 0 too
                rate = bits > rate ? bits : rate;
            }
            if constexpr (with_viscosity) {
                // Pi_ij = -alpha c h mu_ij / rho_ij in one division; approaching pairs only.
                const Real approaching = dot < 0 ? dot : Real(0);
                s -= two_alpha_c_h * approaching / ((r2 + eta2) * (rho_i + rho[j]));
            }
            if constexpr (with_riemann) {
                // The Riemann problem's dissipation, P* - (p_i + p_j)/2 =
                // rho_ij beta (U_L - U_R) / 2 with U_L - U_R = -u_ij.r_ij/r the
                // speed at which the pair closes (0 when it opens) and beta =
                // min(eta (U_L - U_R), c0), in the momentum equation's
                // 2 P* / (rho_i rho_j) beside the pressures' own term; fluid
                // pairs only (fluid_rates.hpp says why).
                const Real closing = dot < 0 ? -dot / (r + Real(1e-12)) : Real(0);
                const Real beta = riemann_eta * closing < c0 ? riemann_eta * closing : c0;
                const Real rho_j = rho[j];
                const Real fluid_pair = kind[j] == Kind::Fluid ? Real(1) : Real(0);
                s += fluid_pair * Real(0.5) * (rho_i + rho_j) * beta * closing / (rho_i * rho_j);
            }
            s *= m[j] * f;
            ax -= s * dx;
            ay -= s * dy;
            az -= s * dz;
        }
        a.c[0][i] = static_cast<double>(ax) + gravity[0];
        a.c[1][i] = static_cast<double>(ay) + gravity[1];
        if constexpr (Dimension == 3)
            a.c[2][i] = static_cast<double>(az) + gravity[2];
        const Real row_rate = std::bit_cast<Real>(rate);
        largest_rate = row_rate > largest_rate ? row_rate : largest_rate;
    }
    return static_cast<double>(largest_rate);
}

// One point's continuity sum, sum_j m_j/rho_j (u_i - u_j) . grad_i W_ij, with
// F(r_ij) either taken from the forces pass (a fluid point's row) or
// evaluated here (a wall's row, which the forces pass does not visit); with
// diffusion, the density-diffusion term over the fluid neighbours divided by
// rho_i (the caller multiplies the sum by rho_i).
template <int Dimension, bool factor_given, Diffusion diffusion, class Real>
Real continuity_sum(std::size_t i, const NeighbourList& neighbours, const KernelTable& kernel,
                    const ContinuityArrays<Real>& in, const Real* given,
                    const DiffusionConstants<Real>& k) {
    // A copy: no aliasing with the sums.
    const MinimumImageOf<Real> image = neighbours.image().template in<Real>();
    constexpr int lanes = lanes_of<Real>;
    const Real *x0 = in.x[0], *x1 = in.x[1], *x2 = in.x[2];
    const Real *u0 = in.u[0], *u1 = in.u[1], *u2 = in.u[2];
    const Real* m_over_rho = in.m_over_rho;
    const Real *rho = in.rho, *fluid = in.fluid, *kh = in.k;
    constexpr bool diffusive = diffusion != Diffusion::none;
    const KernelTable::GradientFactor<Real> gradient_factor = kernel.gradient_factor<Real>();
    const Real xi = x0[i], yi = x1[i], zi = Dimension == 3 ? x2[i] : Real(0);
    const Real ui = u0[i], vi = u1[i], wi = Dimension == 3 ? u2[i] : Real(0);
    const Real rho_i = diffusive ? rho[i] : Real(0);
    const Real k_i = diffusion == Diffusion::fourtakas ? kh[i] : Real(0);
    const Real gx = k.g[0], gy = k.g[1], gz = k.g[2];
    Real sum = 0, spread = 0;
    const std::uint32_t* list = neighbours.begin(i);
    const std::ptrdiff_t count = neighbours.end(i) - list;
    const Real* factor = factor_given ? given + neighbours.first_pair(i) : nullptr;
#pragma omp simd simdlen(lanes) reduction(+ : sum, spread)
    for (std::ptrdiff_t kk = 0; kk < count; ++kk) {
        const GatherIndex<Real> j = static_cast<GatherIndex<Real>>(list[kk]);
        Real dx = xi - x0[j], dy = yi - x1[j];
        Real dz = Dimension == 3 ? zi - x2[j] : Real(0);
        image.apply(dx, dy, dz);
        Real f;
        if constexpr (factor_given)
            f = factor[kk];
        else
            f = gradient_factor(std::sqrt(dx * dx + dy * dy + dz * dz));
        Real dot = (ui - u0[j]) * dx + (vi - u1[j]) * dy;
        if constexpr (Dimension == 3)
            dot += (wi - u2[j]) * dz;
        sum += m_over_rho[j] * f * dot;
        if constexpr (diffusion == Diffusion::molteni) {
            spread -= fluid[j] * (rho[j] - rho_i) * f * m_over_rho[j];
        } else if constexpr (diffusion == Diffusion::fourtakas) {
            // x_j - x_i = -(dx, dy, dz): the hydrostatic rho_j - rho_i.
            const Real down = -(gx * dx + gy * dy + (Dimension == 3 ? gz * dz : Real(0)));
            const Real hydrostatic = Real(0.5) * (k_i + kh[j]) * down;
            spread -= fluid[j] * (rho[j] - rho_i - hydrostatic) * f * m_over_rho[j];
        }
    }
    if constexpr (diffusive)
        return sum + k.two_delta_h_c * spread / rho_i;
    return sum;
}

template <int Dimension, Diffusion diffusion, class Real>
void density_rates(ParticleStore& particles, const NeighbourList& neighbours,
                   const KernelTable& kernel, bool walls_by_continuity,
                   const ContinuityArrays<Real>& in, const Real* fluid_factors,
                   const DiffusionConstants<Real>& k) {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
    const double* rho = particles.scalar(field::density);
    double* drho = particles.scalar(field::density_rate);
    const Kind* kind = particles.kind();

#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const std::size_t p = static_cast<std::size_t>(i);
        if (kind[i] == Kind::Fluid)
            drho[i] = rho[i] * static_cast<double>(continuity_sum<Dimension, true, diffusion>(
                                   p, neighbours, kernel, in, fluid_factors, k));
        else if (kind[i] == Kind::Wall && walls_by_continuity)
            drho[i] = rho[i] *
                      static_cast<double>(continuity_sum<Dimension, false, Diffusion::none, Real>(
                          p, neighbours, kernel, in, nullptr, k));
        else
            drho[i] = 0;
    }
}

// out[i] = factor(i) for every point, into a buffer kept between steps.
template <class Real, class Factor>
Real* per_point(std::vector<Real>& out, std::size_t n, Factor factor) {
    out.resize(n);
    Real* o = out.data();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i)
        o[i] = static_cast<Real>(factor(i));
    return o;
}

// Single-precision copies of the first `count` columns, in one pass over the
// points: to[c][i] = from[c][i] (each `to` resized to n, kept between steps).
struct ColumnCopy {
    std::vector<float>* to;
    const double* from;
};
template <std::size_t capacity>
void copy_in_single(const std::array<ColumnCopy, capacity>& columns, std::size_t count,
                    std::size_t n) {
    std::array<float*, capacity> to{};
    std::array<const double*, capacity> from{};
    for (std::size_t c = 0; c < count; ++c) {
        columns[c].to->resize(n);
        to[c] = columns[c].to->data();
        from[c] = columns[c].from;
    }
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i)
        for (std::size_t c = 0; c < count; ++c)
            to[c][i] = static_cast<float>(from[c][i]);
}

template <class Real>
double run_accelerations(ParticleStore& particles, const NeighbourList& neighbours,
                         const KernelTable& kernel, const Eigen::Vector3d& gravity,
                         const ArtificialViscosity& viscosity, const ForceArrays<Real>& in,
                         Real* factor, bool measure_rate) {
    auto run = [&]<int Dimension, Dissipation form, bool measured>() {
        return accelerations<Dimension, form, measured>(particles, neighbours, kernel, gravity,
                                                        viscosity, in, factor);
    };
    auto with_rate = [&]<int Dimension, Dissipation form>() {
        return measure_rate ? run.template operator()<Dimension, form, true>()
                            : run.template operator()<Dimension, form, false>();
    };
    auto in_dimension = [&]<Dissipation form>() {
        return particles.dimension() == 3 ? with_rate.template operator()<3, form>()
                                          : with_rate.template operator()<2, form>();
    };
    const bool monaghan = viscosity.alpha > 0, riemann = viscosity.riemann_eta > 0;
    if (monaghan && riemann)
        return in_dimension.template operator()<Dissipation::both>();
    if (monaghan)
        return in_dimension.template operator()<Dissipation::monaghan>();
    if (riemann)
        return in_dimension.template operator()<Dissipation::riemann>();
    return in_dimension.template operator()<Dissipation::none>();
}

template <class Real>
void run_density_rates(ParticleStore& particles, const NeighbourList& neighbours,
                       const KernelTable& kernel, bool walls_by_continuity,
                       const ContinuityArrays<Real>& in, const Real* factors,
                       const DensityDiffusion& diffusion) {
    const DiffusionConstants<Real> k = constants_of<Real>(diffusion);
    auto run = [&]<int Dimension, Diffusion form>() {
        density_rates<Dimension, form>(particles, neighbours, kernel, walls_by_continuity, in,
                                       factors, k);
    };
    auto in_dimension = [&]<Diffusion form>() {
        if (particles.dimension() == 3)
            run.template operator()<3, form>();
        else
            run.template operator()<2, form>();
    };
    switch (diffusion.type) {
        case DensityDiffusion::Type::None:
            in_dimension.template operator()<Diffusion::none>();
            break;
        case DensityDiffusion::Type::MolteniColagrossi:
            in_dimension.template operator()<Diffusion::molteni>();
            break;
        case DensityDiffusion::Type::Fourtakas:
            in_dimension.template operator()<Diffusion::fourtakas>();
            break;
    }
}

}  // namespace

void compute_accelerations(ParticleStore& particles, const NeighbourList& neighbours,
                           const KernelTable& kernel, const Eigen::Vector3d& gravity,
                           const ArtificialViscosity& viscosity, PairTerms& terms,
                           Precision precision) {
    const std::size_t n = particles.size();
    const double* rho = particles.scalar(field::density);
    const double* p = particles.scalar(field::pressure);
    // In double precision always: the body loads read it.
    const double* q = per_point(terms.pressure_over_density2, n,
                                [&](std::ptrdiff_t i) { return p[i] / (rho[i] * rho[i]); });
    const ConstVectorColumns x = std::as_const(particles).vector(field::position);
    const ConstVectorColumns u = std::as_const(particles).vector(field::velocity);
    const double* m = particles.scalar(field::mass);
    // Both dissipative terms read the velocities and densities.
    const bool viscous = viscosity.alpha > 0 || viscosity.riemann_eta > 0;
    const bool with_velocities = viscous || terms.measure_separation_rate;
    terms.precision = precision;

    if (precision == Precision::Double) {
        terms.gradient_factor.resize(neighbours.pair_count());
        const ForceArrays<double> in{{x.c[0], x.c[1], x.c[2]}, {u.c[0], u.c[1], u.c[2]}, rho, m, q};
        terms.separation_rate =
            run_accelerations(particles, neighbours, kernel, gravity, viscosity, in,
                              terms.gradient_factor.data(), terms.measure_separation_rate);
        return;
    }
    if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
        throw std::runtime_error(
            "single-precision pair sums index points with signed 32-bit "
            "integers: " +
            std::to_string(n) + " points are too many for them (use /fluid/precision double)");
    SinglePrecisionCopies& c = terms.single;
    std::array<ColumnCopy, 9> columns{};
    std::size_t count = 0;
    for (int d = 0; d < particles.dimension(); ++d) {
        columns[count++] = {&c.position[d], x.c[d]};
        if (with_velocities)
            columns[count++] = {&c.velocity[d], u.c[d]};
    }
    columns[count++] = {&c.pressure_over_density2, q};
    columns[count++] = {&c.mass, m};
    if (viscous)
        columns[count++] = {&c.density, rho};
    copy_in_single(columns, count, n);
    ForceArrays<float> in{};
    for (int d = 0; d < particles.dimension(); ++d) {
        in.x[d] = c.position[d].data();
        in.u[d] = with_velocities ? c.velocity[d].data() : nullptr;
    }
    in.p_over_rho2 = c.pressure_over_density2.data();
    in.m = c.mass.data();
    in.rho = viscous ? c.density.data() : nullptr;
    terms.gradient_factor_single.resize(neighbours.pair_count());
    terms.separation_rate =
        run_accelerations(particles, neighbours, kernel, gravity, viscosity, in,
                          terms.gradient_factor_single.data(), terms.measure_separation_rate);
}

void compute_density_rates(ParticleStore& particles, const NeighbourList& neighbours,
                           const KernelTable& kernel, bool walls_by_continuity, PairTerms& terms,
                           const DensityDiffusion& diffusion) {
    const std::size_t n = particles.size();
    const double* rho = particles.scalar(field::density);
    const double* m = particles.scalar(field::mass);
    const Kind* kind = particles.kind();
    const ConstVectorColumns x = std::as_const(particles).vector(field::position);
    const ConstVectorColumns u = std::as_const(particles).vector(field::velocity_half);
    auto m_over_rho = [&](std::ptrdiff_t i) { return m[i] / rho[i]; };
    auto is_fluid = [&](std::ptrdiff_t i) { return kind[i] == Kind::Fluid ? 1.0 : 0.0; };
    const bool diffusive = diffusion.type != DensityDiffusion::Type::None;
    if (diffusion.type == DensityDiffusion::Type::Fourtakas && !diffusion.hydrostatic_gradient)
        throw std::logic_error("Fourtakas's density diffusion without each point's rho / c^2");

    // The fluid rows' F(r) from the forces pass of this step, over this neighbour list.
    const std::size_t factors = terms.precision == Precision::Double
                                    ? terms.gradient_factor.size()
                                    : terms.gradient_factor_single.size();
    if (factors != neighbours.pair_count())
        throw std::logic_error("compute_density_rates before compute_accelerations");

    if (terms.precision == Precision::Double) {
        ContinuityArrays<double> in{{x.c[0], x.c[1], x.c[2]},
                                    {u.c[0], u.c[1], u.c[2]},
                                    per_point(terms.mass_over_density, n, m_over_rho)};
        if (diffusive) {
            in.rho = rho;
            in.fluid = per_point(terms.fluid, n, is_fluid);
            in.k = diffusion.hydrostatic_gradient;
        }
        run_density_rates(particles, neighbours, kernel, walls_by_continuity, in,
                          terms.gradient_factor.data(), diffusion);
        return;
    }
    // The positions' copies are the forces pass's: the points have not moved since.
    SinglePrecisionCopies& c = terms.single;
    std::array<ColumnCopy, 5> columns{};
    std::size_t count = 0;
    for (int d = 0; d < particles.dimension(); ++d)
        columns[count++] = {&c.velocity[d], u.c[d]};
    if (diffusive)
        columns[count++] = {&c.density, rho};
    if (diffusion.hydrostatic_gradient)
        columns[count++] = {&c.hydrostatic_gradient, diffusion.hydrostatic_gradient};
    copy_in_single(columns, count, n);
    ContinuityArrays<float> in{};
    for (int d = 0; d < particles.dimension(); ++d) {
        in.x[d] = c.position[d].data();
        in.u[d] = c.velocity[d].data();
    }
    in.m_over_rho = per_point(c.mass_over_density, n, m_over_rho);
    if (diffusive) {
        in.rho = c.density.data();
        in.fluid = per_point(c.fluid, n, is_fluid);
        in.k = diffusion.hydrostatic_gradient ? c.hydrostatic_gradient.data() : nullptr;
    }
    run_density_rates(particles, neighbours, kernel, walls_by_continuity, in,
                      terms.gradient_factor_single.data(), diffusion);
}

}  // namespace swell
