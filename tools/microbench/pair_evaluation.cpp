// The forces and continuity passes two ways, on a jittered 3D lattice of
// fluid points, to measure what evaluating each pair once would pay:
//   FullRows  compute_accelerations, the core's pass: every fluid row lists
//             all its neighbours, so each pair is evaluated from both ends;
//   HalfRows  a prototype of the symmetric pass: row i lists only j > i, the
//             pair's term is formed once and written to both ends (i in
//             registers, j into the buffer of the fixed chunk of rows that
//             found it), and the buffers are summed in chunk order, so the
//             result does not depend on the number of threads.
// FullContinuity and HalfContinuity do the same for the continuity pass (in
// double; the half pass reads the forces prototype's F(r_ij), as the core's
// reads the forces pass's).
// The prototype is not the core's: it has no walls, no periodic image (its
// buffers would then reach across the store) and no separation rate; it is
// the best case of the idea. Its half rows are taken from the full list
// outside the timed loop, so the search's half is not in it (a half stencil
// would test half the candidate cells: at most 0.5 of the search).
// range(0): points per side; range(1): 100 x h / spacing; range(2): 1 for
// single-precision sums. Items per second = points per second.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <type_traits>
#include <utility>
#include <vector>

#include "fluid/fluid_rates.hpp"
#include "fluid/kernel_table.hpp"
#include "neighbors/cell_list.hpp"
#include "neighbors/neighbour_list.hpp"
#include "plugin/plugin_registry.hpp"
#include "swell/fields.hpp"

namespace {

constexpr double spacing = 0.02, rho0 = 1000, c0 = 40, alpha = 0.1;

struct Case {
    swell::ParticleStore store{3};
    swell::Domain domain;
    swell::KernelTable kernel;
    swell::CellList cells;
    swell::NeighbourList list;
    double h = 0;
};

std::unique_ptr<Case> make_case(int side, double h_over_spacing) {
    auto c = std::make_unique<Case>();
    c->h = h_over_spacing * spacing;
    swell::ParticleStore& s = c->store;
    s.add_points(static_cast<std::size_t>(side) * side * side, swell::Kind::Fluid);
    for (const char* v :
         {swell::field::velocity, swell::field::velocity_half, swell::field::acceleration})
        s.declare_vector(v);
    for (const char* f : {swell::field::density, swell::field::density_rate, swell::field::pressure,
                          swell::field::mass})
        s.declare_scalar(f);
    std::mt19937_64 engine(11);
    std::uniform_real_distribution<double> jitter(-0.1 * spacing, 0.1 * spacing);
    std::uniform_real_distribution<double> unit(-1, 1);
    const swell::VectorColumns x = s.vector(swell::field::position);
    const swell::VectorColumns u = s.vector(swell::field::velocity);
    double *rho = s.scalar(swell::field::density), *p = s.scalar(swell::field::pressure),
           *m = s.scalar(swell::field::mass);
    std::size_t k = 0;
    for (int a = 0; a < side; ++a)
        for (int b = 0; b < side; ++b)
            for (int cc = 0; cc < side; ++cc, ++k) {
                const int at[3] = {cc, b, a};
                for (int d = 0; d < 3; ++d) {
                    x.c[d][k] = (at[d] + 0.5) * spacing + jitter(engine);
                    u.c[d][k] = 0.5 * unit(engine);
                }
                for (int d = 0; d < 3; ++d)
                    s.vector(swell::field::velocity_half).c[d][k] = u.c[d][k] + 0.01 * unit(engine);
                rho[k] = rho0 * (1 + 0.01 * unit(engine));
                p[k] = c0 * c0 * (rho[k] - rho0);
                m[k] = rho0 * spacing * spacing * spacing;
            }
    c->domain.dimension = 3;
    c->domain.min = Eigen::Vector3d::Zero();
    c->domain.max = Eigen::Vector3d::Constant(side * spacing);
    static swell::PluginRegistry registry({std::filesystem::path(SWELL_PLUGIN_DIR)});
    static const swell::Json none = swell::Json::object();
    swell::PluginContext context;
    context.dimension = 3;
    context.pointer = "/fluid/kernel";
    const auto kernel = registry.create<swell::Kernel>(
        "cubic_spline", swell::Parameters(none, "/fluid/kernel"), context);
    c->kernel = swell::KernelTable(*kernel, c->h, 3);
    // Cell order, as the core sorts the store every few steps.
    c->cells.build(s, c->domain, c->kernel.radius());
    std::array<bool, swell::kind_count> rows{};
    rows[static_cast<int>(swell::Kind::Fluid)] = true;
    c->list.build(c->cells, s, rows);
    return c;
}

swell::ArtificialViscosity viscosity_of(const Case& c) {
    return {alpha, c0, c.h};
}

// Half rows in one array, and the chunks' ranges of points.
template <class Real>
struct HalfList {
    std::vector<std::uint32_t> j;
    std::vector<std::size_t> first;  // per point and one past the last
    // A chunk's buffer spans the points its rows reach ahead of it (a slab of
    // the lattice): with 256 rows zeroing and summing the buffers took 23% of
    // the pass; 1,024 makes that a third (docs/performance.md).
    static constexpr std::size_t chunk = 1024;
    std::vector<std::size_t> reach;          // per chunk, one past the largest point it writes
    std::vector<std::vector<Real>> buffers;  // per chunk, 3 x (reach - chunk start)
    std::vector<Real> factor;
};

template <class Real>
HalfList<Real> half_of(const swell::NeighbourList& full, std::size_t n) {
    HalfList<Real> h;
    h.first.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        for (const std::uint32_t* p = full.begin(i); p != full.end(i); ++p)
            if (*p > i)
                h.j.push_back(*p);
        h.first[i + 1] = h.j.size();
    }
    constexpr std::size_t chunk = HalfList<Real>::chunk;
    const std::size_t chunks = (n + chunk - 1) / chunk;
    h.reach.assign(chunks, 0);
    h.buffers.resize(chunks);
    for (std::size_t c = 0; c < chunks; ++c) {
        const std::size_t a = c * chunk, b = std::min(n, a + chunk);
        std::size_t r = b;
        for (std::size_t k = h.first[a]; k < h.first[b]; ++k)
            r = std::max<std::size_t>(r, h.j[k] + 1);
        h.reach[c] = r;
        h.buffers[c].assign(3 * (r - a), Real(0));
    }
    h.factor.resize(h.j.size());
    return h;
}

// What the pass reads, in the precision of its sums: the store's columns in
// double, copies made in every pass in single (as the core's pass does).
template <class Real>
struct Inputs {
    std::vector<Real> copies[9];
    const Real *x[3], *u[3], *rho, *m, *q;
};

template <class Real>
void prepare(const Case& c, const std::vector<double>& q, Inputs<Real>& in) {
    const swell::ParticleStore& s = c.store;
    const swell::ConstVectorColumns x = s.vector(swell::field::position);
    const swell::ConstVectorColumns u = s.vector(swell::field::velocity);
    const double* from[9] = {x.c[0],
                             x.c[1],
                             x.c[2],
                             u.c[0],
                             u.c[1],
                             u.c[2],
                             s.scalar(swell::field::density),
                             s.scalar(swell::field::mass),
                             q.data()};
    const Real** to[9] = {&in.x[0], &in.x[1], &in.x[2], &in.u[0], &in.u[1],
                          &in.u[2], &in.rho,  &in.m,    &in.q};
    const std::size_t n = s.size();
    for (int k = 0; k < 9; ++k) {
        if constexpr (std::is_same_v<Real, double>) {
            *to[k] = from[k];
        } else {
            in.copies[k].resize(n);
            Real* o = in.copies[k].data();
            const double* f = from[k];
#pragma omp parallel for schedule(static)
            for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i)
                o[i] = static_cast<Real>(f[i]);
            *to[k] = o;
        }
    }
}

// Chunk cc's rows [begin, end) and its buffer's width (its reach past begin).
struct ChunkRows {
    std::size_t begin, end, width;
};
template <class Real>
ChunkRows rows_of(const HalfList<Real>& h, std::size_t n, std::ptrdiff_t cc) {
    const std::size_t begin = static_cast<std::size_t>(cc) * HalfList<Real>::chunk;
    return {begin, std::min(n, begin + HalfList<Real>::chunk),
            h.reach[static_cast<std::size_t>(cc)] - begin};
}

// body(rows, buffer) for every chunk, in parallel, its buffer's `components`
// runs of its width zeroed first.
template <class Real, class Body>
void for_each_chunk(HalfList<Real>& h, std::size_t n, int components, Body body) {
    const std::ptrdiff_t chunks = static_cast<std::ptrdiff_t>(h.reach.size());
#pragma omp parallel for schedule(dynamic, 1)
    for (std::ptrdiff_t cc = 0; cc < chunks; ++cc) {
        const ChunkRows rows = rows_of(h, n, cc);
        Real* buffer = h.buffers[static_cast<std::size_t>(cc)].data();
        std::fill(buffer, buffer + components * rows.width, Real(0));
        body(rows, buffer);
    }
}

// out[d][i] += each chunk's buffer d at point i, over the chunks that reach
// i, in chunk order (a chunk's buffer holds `components` runs of its width).
template <class Real>
void add_chunk_sums(const HalfList<Real>& h, std::size_t n, int components, double* const* out) {
    constexpr std::size_t chunk = HalfList<Real>::chunk;
    const std::ptrdiff_t chunks = static_cast<std::ptrdiff_t>(h.reach.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t cc = 0; cc < chunks; ++cc) {
        const std::size_t a0 = static_cast<std::size_t>(cc) * chunk;
        const std::size_t b0 = std::min(n, a0 + chunk);
        for (std::ptrdiff_t from = 0; from <= cc; ++from) {
            const std::size_t f0 = static_cast<std::size_t>(from) * chunk;
            const std::size_t reach = h.reach[from];
            if (reach <= a0)
                continue;
            const std::size_t width = reach - f0;
            const Real* b = h.buffers[from].data();
            const std::size_t end = std::min(b0, reach);
            for (int d = 0; d < components; ++d)
                for (std::size_t i = a0; i < end; ++i)
                    out[d][i] += static_cast<double>(b[d * width + (i - f0)]);
        }
    }
}

template <class Real>
void symmetric_accelerations(const Case& c, HalfList<Real>& h, const Inputs<Real>& in,
                             double* a[3]) {
    const std::size_t n = c.store.size();
    constexpr int lanes = 64 / static_cast<int>(sizeof(Real));
    const Real two_alpha_c_h = static_cast<Real>(2 * alpha * c0 * c.h);
    const Real eta2 = static_cast<Real>(0.01 * c.h * c.h);
    const auto F = c.kernel.gradient_factor<Real>();
    const Real *x0 = in.x[0], *x1 = in.x[1], *x2 = in.x[2], *u0 = in.u[0], *u1 = in.u[1],
               *u2 = in.u[2], *pq = in.q, *rho = in.rho, *m = in.m;
    for_each_chunk(h, n, 3, [&](const ChunkRows& rows, Real* bx) {
        const std::size_t a0 = rows.begin;
        Real *by = bx + rows.width, *bz = by + rows.width;
        for (std::size_t i = a0; i < rows.end; ++i) {
            const Real xi = x0[i], yi = x1[i], zi = x2[i], ui = u0[i], vi = u1[i], wi = u2[i];
            const Real qi = pq[i], rho_i = rho[i], m_i = m[i];
            Real ax = 0, ay = 0, az = 0;
            const std::uint32_t* list = h.j.data() + h.first[i];
            const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(h.first[i + 1] - h.first[i]);
            Real* factor = h.factor.data() + h.first[i];
#pragma omp simd simdlen(lanes) reduction(+ : ax, ay, az)
            for (std::ptrdiff_t k = 0; k < count; ++k) {
                // Signed 32-bit, as the gathers take it (as the core's single loops do).
                const std::int32_t j = static_cast<std::int32_t>(list[k]);
                const Real dx = xi - x0[j], dy = yi - x1[j], dz = zi - x2[j];
                const Real r2 = dx * dx + dy * dy + dz * dz;
                const Real f = F(std::sqrt(r2));
                factor[k] = f;
                const Real dot = (ui - u0[j]) * dx + (vi - u1[j]) * dy + (wi - u2[j]) * dz;
                const Real approaching = dot < 0 ? dot : Real(0);
                const Real s =
                    (qi + pq[j] - two_alpha_c_h * approaching / ((r2 + eta2) * (rho_i + rho[j]))) *
                    f;
                ax -= m[j] * s * dx;
                ay -= m[j] * s * dy;
                az -= m[j] * s * dz;
                // j - a0: distinct within a row, so the scatter has no conflict.
                const std::int32_t o = j - static_cast<std::int32_t>(a0);
                bx[o] += m_i * s * dx;
                by[o] += m_i * s * dy;
                bz[o] += m_i * s * dz;
            }
            bx[i - a0] += ax;
            by[i - a0] += ay;
            bz[i - a0] += az;
        }
    });
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
        a[0][i] = 0;
        a[1][i] = 0;
        a[2][i] = -9.81;
    }
    add_chunk_sums(h, n, 3, a);
}

std::vector<double> pressure_over_density2(const Case& c) {
    const std::size_t n = c.store.size();
    std::vector<double> q(n);
    const double *rho = c.store.scalar(swell::field::density),
                 *p = c.store.scalar(swell::field::pressure);
    for (std::size_t i = 0; i < n; ++i)
        q[i] = p[i] / (rho[i] * rho[i]);
    return q;
}

swell::Precision precision_of(std::int64_t single) {
    return single ? swell::Precision::Single : swell::Precision::Double;
}

// range(2): 1 for single precision sums.
void FullRows(benchmark::State& state) {
    const auto c =
        make_case(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)) / 100.0);
    swell::PairTerms terms;
    const swell::Precision precision = precision_of(state.range(2));
    // Once before the timings: the per-pair buffer is then allocated and touched.
    swell::compute_accelerations(c->store, c->list, c->kernel, Eigen::Vector3d(0, 0, -9.81),
                                 viscosity_of(*c), terms, precision);
    for (auto _ : state) {
        swell::compute_accelerations(c->store, c->list, c->kernel, Eigen::Vector3d(0, 0, -9.81),
                                     viscosity_of(*c), terms, precision);
        benchmark::DoNotOptimize(c->store.scalar("acceleration.0"));
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(c->store.size()));
    state.counters["pairs_per_point"] =
        static_cast<double>(c->list.pair_count()) / static_cast<double>(c->store.size());
}

template <class Real>
void half_rows(benchmark::State& state) {
    const auto c =
        make_case(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)) / 100.0);
    const std::size_t n = c->store.size();
    HalfList<Real> h = half_of<Real>(c->list, n);
    std::vector<double> q(n);
    const double *rho = c->store.scalar(swell::field::density),
                 *p = c->store.scalar(swell::field::pressure);
    const swell::VectorColumns acc = c->store.vector(swell::field::acceleration);
    double* a[3] = {acc.c[0], acc.c[1], acc.c[2]};
    Inputs<Real> in;
    prepare(*c, q, in);
    symmetric_accelerations(*c, h, in, a);  // buffers touched before the timings
    for (auto _ : state) {
        // The per-point factor and the copies, as the core's pass forms them.
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i)
            q[i] = p[i] / (rho[i] * rho[i]);
        prepare(*c, q, in);
        symmetric_accelerations(*c, h, in, a);
        benchmark::DoNotOptimize(a[0]);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
    state.counters["pairs_per_point"] = static_cast<double>(h.j.size()) / static_cast<double>(n);
}

void HalfRows(benchmark::State& state) {
    if (state.range(2))
        half_rows<float>(state);
    else
        half_rows<double>(state);
}

// The prototype's accelerations from the store's state, into `out`.
template <class Real>
void half_row_accelerations(const Case& c, HalfList<Real>& h, std::vector<double> (&out)[3]) {
    const std::vector<double> q = pressure_over_density2(c);
    Inputs<Real> in;
    prepare(c, q, in);
    double* a[3];
    for (int d = 0; d < 3; ++d) {
        out[d].resize(c.store.size());
        a[d] = out[d].data();
    }
    symmetric_accelerations(c, h, in, a);
}

// The two passes agree: in double to rounding, in single to single's rounding
// (run once, before the timings).
template <class Real>
double largest_difference(Case& c) {
    const std::size_t n = c.store.size();
    swell::PairTerms terms;
    swell::compute_accelerations(c.store, c.list, c.kernel, Eigen::Vector3d(0, 0, -9.81),
                                 viscosity_of(c), terms);
    std::vector<double> full[3];
    const swell::ConstVectorColumns acc = c.store.vector(swell::field::acceleration);
    for (int d = 0; d < 3; ++d)
        full[d].assign(acc.c[d], acc.c[d] + n);
    HalfList<Real> h = half_of<Real>(c.list, n);
    std::vector<double> half[3];
    half_row_accelerations(c, h, half);
    const std::vector<double>* a = half;
    double worst = 0, scale = 0;
    for (int d = 0; d < 3; ++d)
        for (std::size_t i = 0; i < n; ++i) {
            worst = std::max(worst, std::abs(a[d][i] - full[d][i]));
            scale = std::max(scale, std::abs(full[d][i]));
        }
    return worst / scale;
}

void Agreement(benchmark::State& state) {
    const auto c =
        make_case(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)) / 100.0);
    double d = 0;
    for (auto _ : state)
        d = state.range(2) ? largest_difference<float>(*c) : largest_difference<double>(*c);
    state.counters["largest_difference_over_largest_acceleration"] = d;
}

// Continuity the same way, in double: drho_i = rho_i sum_j m_j/rho_j F_ij
// (u_i - u_j).(x_i - x_j) over the half rows, the term's j side
// (m_i/rho_i F_ij times the same dot product) into the chunk's buffer. F_ij is
// the forces prototype's, as the core's continuity reads the forces pass's.
void symmetric_density_rates(Case& c, HalfList<double>& h, std::vector<double>& m_over_rho) {
    swell::ParticleStore& s = c.store;
    const std::size_t n = s.size();
    const swell::ConstVectorColumns x = std::as_const(s).vector(swell::field::position);
    const swell::ConstVectorColumns u = std::as_const(s).vector(swell::field::velocity_half);
    const double *rho = s.scalar(swell::field::density), *m = s.scalar(swell::field::mass);
    double* drho = s.scalar(swell::field::density_rate);
    m_over_rho.resize(n);
    double* mor = m_over_rho.data();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i)
        mor[i] = m[i] / rho[i];
    const double *x0 = x.c[0], *x1 = x.c[1], *x2 = x.c[2], *u0 = u.c[0], *u1 = u.c[1], *u2 = u.c[2];
    for_each_chunk(h, n, 1, [&](const ChunkRows& rows, double* b) {
        const std::size_t a0 = rows.begin;
        for (std::size_t i = a0; i < rows.end; ++i) {
            const double xi = x0[i], yi = x1[i], zi = x2[i], ui = u0[i], vi = u1[i], wi = u2[i];
            const double mor_i = mor[i];
            double sum = 0;
            const std::uint32_t* list = h.j.data() + h.first[i];
            const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(h.first[i + 1] - h.first[i]);
            const double* factor = h.factor.data() + h.first[i];
#pragma omp simd simdlen(8) reduction(+ : sum)
            for (std::ptrdiff_t k = 0; k < count; ++k) {
                const std::int32_t j = static_cast<std::int32_t>(list[k]);
                const double w =
                    factor[k] * ((ui - u0[j]) * (xi - x0[j]) + (vi - u1[j]) * (yi - x1[j]) +
                                 (wi - u2[j]) * (zi - x2[j]));
                sum += mor[j] * w;
                b[j - static_cast<std::int32_t>(a0)] += mor_i * w;
            }
            b[i - a0] += sum;
        }
    });
    std::fill(drho, drho + n, 0.0);
    double* out[1] = {drho};
    add_chunk_sums(h, n, 1, out);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i)
        drho[i] *= rho[i];
}

void FullContinuity(benchmark::State& state) {
    const auto c =
        make_case(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)) / 100.0);
    swell::PairTerms terms;
    swell::compute_accelerations(c->store, c->list, c->kernel, Eigen::Vector3d(0, 0, -9.81),
                                 viscosity_of(*c), terms);
    swell::compute_density_rates(c->store, c->list, c->kernel, false, terms);
    for (auto _ : state) {
        swell::compute_density_rates(c->store, c->list, c->kernel, false, terms);
        benchmark::DoNotOptimize(c->store.scalar(swell::field::density_rate));
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(c->store.size()));
}

// The half rows, with the forces prototype's F(r_ij) for their pairs.
HalfList<double> half_rows_with_factors(Case& c) {
    HalfList<double> h = half_of<double>(c.list, c.store.size());
    std::vector<double> a[3];
    half_row_accelerations(c, h, a);
    return h;
}

void HalfContinuity(benchmark::State& state) {
    const auto c =
        make_case(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)) / 100.0);
    HalfList<double> h = half_rows_with_factors(*c);
    std::vector<double> m_over_rho;
    symmetric_density_rates(*c, h, m_over_rho);  // buffers touched before the timings
    for (auto _ : state) {
        symmetric_density_rates(*c, h, m_over_rho);
        benchmark::DoNotOptimize(c->store.scalar(swell::field::density_rate));
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(c->store.size()));
}

void ContinuityAgreement(benchmark::State& state) {
    const auto c =
        make_case(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)) / 100.0);
    const std::size_t n = c->store.size();
    swell::PairTerms terms;
    swell::compute_accelerations(c->store, c->list, c->kernel, Eigen::Vector3d(0, 0, -9.81),
                                 viscosity_of(*c), terms);
    swell::compute_density_rates(c->store, c->list, c->kernel, false, terms);
    const double* drho = c->store.scalar(swell::field::density_rate);
    const std::vector<double> full(drho, drho + n);
    double worst = 0, scale = 0;
    for (auto _ : state) {
        HalfList<double> h = half_rows_with_factors(*c);
        std::vector<double> m_over_rho;
        symmetric_density_rates(*c, h, m_over_rho);
        for (std::size_t i = 0; i < n; ++i) {
            worst = std::max(worst, std::abs(drho[i] - full[i]));
            scale = std::max(scale, std::abs(full[i]));
        }
    }
    state.counters["largest_difference_over_largest_rate"] = worst / scale;
}

}  // namespace

BENCHMARK(Agreement)->ArgsProduct({{20}, {100, 173}, {0, 1}})->Iterations(1);
BENCHMARK(FullRows)
    ->ArgsProduct({{40}, {100, 173}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(HalfRows)
    ->ArgsProduct({{40}, {100, 173}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(ContinuityAgreement)->ArgsProduct({{20}, {100, 173}})->Iterations(1);
BENCHMARK(FullContinuity)
    ->ArgsProduct({{40}, {100, 173}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(HalfContinuity)
    ->ArgsProduct({{40}, {100, 173}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
