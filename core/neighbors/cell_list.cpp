#include "neighbors/cell_list.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#endif

namespace swell {

// x_cells_per_radius (cell_list.hpp): finer cells cut the rows closer to the
// sphere; past 4 the longer cell table and the shorter runs cost more than
// they save.

double cells_over(const Eigen::Vector3d& extent, int dimension, double radius) {
    double cells = 1;
    for (int d = 0; d < dimension; ++d) {
        const double edge = radius / (d == 0 ? x_cells_per_radius : 1);
        cells *= std::max(1.0, std::floor(extent[d] / edge) + 1);
    }
    return cells;
}

void CellList::build(const ParticleStore& particles, const Domain& domain, double radius) {
    dimension_ = particles.dimension();
    radius_ = radius;
    radius2_ = radius * radius;
    const std::size_t n = particles.size();
    ConstVectorColumns x = particles.vector("position");
    cells_ = {1, 1, 1};
    for (int d = 0; d < 3; ++d) {
        periodic_[d] = d < dimension_ && domain.periodic[d];
        const double per_radius = d == 0 ? x_cells_per_radius : 1;
        double lo = 0, hi = 0;
        if (d >= dimension_) {
            edge_[d] = radius;
        } else if (periodic_[d]) {
            lo = domain.min[d];
            hi = domain.max[d];
            period_[d] = hi - lo;
            // A period written as exactly 3 radii in decimals is accepted; the
            // cell edge is then short of the radius by at most 1e-9 of it,
            // which no lattice can exploit.
            if (!period_holds_three_radii(period_[d], radius))
                throw std::runtime_error(
                    "periodic axis " + std::to_string(d) + " is " +
                    nlohmann::json(period_[d]).dump() + " long, less than 3 support radii (" +
                    nlohmann::json(3 * radius).dump() + "): enlarge the domain");
            // Cells a little larger than radius / per_radius, tiling the period exactly.
            cells_[d] = static_cast<int>(std::floor(period_[d] * per_radius / radius + 1e-9));
            edge_[d] = period_[d] / cells_[d];
        } else {
            lo = std::numeric_limits<double>::max();
            hi = std::numeric_limits<double>::lowest();
            const double* xd = x.c[d];
            const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for reduction(min : lo) reduction(max : hi)
            for (std::ptrdiff_t i = 0; i < count; ++i) {
                lo = std::min(lo, xd[i]);
                hi = std::max(hi, xd[i]);
            }
            if (n == 0)
                lo = hi = 0;
            edge_[d] = radius / per_radius;
            cells_[d] = std::max(1, static_cast<int>(std::floor((hi - lo) / edge_[d])) + 1);
        }
        origin_[d] = lo;
        inverse_edge_[d] = 1.0 / edge_[d];
    }
    const std::size_t total = static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2];
    if (static_cast<double>(total) > max_cells)
        throw std::runtime_error(
            "too many cells for the neighbour search: the points spread over " +
            std::to_string(total) + " cells (is a point far outside the domain?)");

    // The search works on positions wrapped into the period (a point may sit
    // a little outside it until the periodic boundary moves it, or exactly on
    // the upper face), so that a point's cell and its coordinates agree.
    // Everything but the counting sort's two passes runs in parallel; the
    // sort is serial (one increment and one write per point) and keeps the
    // points of a cell in the store's order, so the result does not depend
    // on the number of threads.
    const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(n);
    for (int d = 0; d < 3; ++d)
        wrapped_[d].resize(n);
    cell_of_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        int c[3] = {0, 0, 0};
        for (int d = 0; d < 3; ++d) {
            double v = d < dimension_ ? x.c[d][i] : 0.0;
            if (periodic_[d])
                v -= period_[d] * std::floor((v - origin_[d]) / period_[d]);
            wrapped_[d][static_cast<std::size_t>(i)] = v;
            if (d < dimension_) {
                const int k = static_cast<int>(std::floor((v - origin_[d]) * inverse_edge_[d]));
                c[d] = k < 0 ? 0 : (k >= cells_[d] ? cells_[d] - 1 : k);
            }
        }
        cell_of_[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(
            (static_cast<std::size_t>(c[2]) * cells_[1] + c[1]) * cells_[0] + c[0]);
    }
    cell_start_.assign(total + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
        ++cell_start_[cell_of_[i] + 1];
    for (std::size_t c = 0; c < total; ++c)
        cell_start_[c + 1] += cell_start_[c];
    sorted_.resize(n);
    fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
        sorted_[fill_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    rank_.resize(n);
    for (int d = 0; d < 3; ++d)
        sorted_position_[d].resize(n);
    sorted_is_wall_.resize(n);
    const Kind* kind = particles.kind();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < count; ++k) {
        const std::uint32_t i = sorted_[static_cast<std::size_t>(k)];
        rank_[i] = static_cast<std::uint32_t>(k);
        for (int d = 0; d < 3; ++d)
            sorted_position_[d][static_cast<std::size_t>(k)] = wrapped_[d][i];
        sorted_is_wall_[static_cast<std::size_t>(k)] = kind[i] == Kind::Wall ? 1u : 0u;
    }
    walls_before_.resize(n + 1);
    walls_before_[0] = 0;
    for (std::size_t k = 0; k < n; ++k)
        walls_before_[k + 1] = walls_before_[k] + sorted_is_wall_[k];
}

// The store has just been put into cell_order(): point k of the new order is
// the one that sat at sorted_[k]. The bins and the cell-ordered positions are
// unchanged, and a cell's points keep their order, so the numbering becomes
// the identity, exactly as a fresh build() would find it.
void CellList::follow_cell_order() {
    const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(sorted_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < count; ++k) {
        sorted_[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(k);
        rank_[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(k);
    }
}

int CellList::runs_around(std::size_t i, Run* runs) const {
    const std::uint32_t rank = rank_[i];
    const double xi[3] = {sorted_position_[0][rank], sorted_position_[1][rank],
                          sorted_position_[2][rank]};
    // The point's cell from its position, as build() found it (three integer
    // divisions to decode the cell's number would cost more than this).
    int ci[3] = {0, 0, 0};
    for (int d = 0; d < dimension_; ++d) {
        const int k = static_cast<int>(std::floor((xi[d] - origin_[d]) * inverse_edge_[d]));
        ci[d] = k < 0 ? 0 : (k >= cells_[d] ? cells_[d] - 1 : k);
    }
    // A hair of slack, so that rounding in the cuts never drops a neighbour.
    const double reach2 = radius2_ * (1 + 1e-12);

    // The distance from point i to the slab of cells c (unwrapped) on an axis
    // of one-radius cells; 0 in its own slab.
    auto gap = [&](int axis, int c) {
        if (c == ci[axis])
            return 0.0;
        const double g = c > ci[axis] ? origin_[axis] + c * edge_[axis] - xi[axis]
                                      : xi[axis] - (origin_[axis] + (c + 1) * edge_[axis]);
        return std::max(g, 0.0);
    };
    // Wraps cell c on `axis`; false when it falls off a closed axis. A cell
    // below the lower end is the top cell: its points' image next to point i
    // lies one period down, so r_i - r_j gains a period (and the other way
    // round above the upper end).
    auto wrap = [&](int axis, int& c, double& shift) {
        shift = 0;
        if (c >= 0 && c < cells_[axis])
            return true;
        if (!periodic_[axis])
            return false;
        shift = c < 0 ? period_[axis] : -period_[axis];
        c = c < 0 ? c + cells_[axis] : c - cells_[axis];
        return true;
    };

    // The x cells within one radius, the same for every row: cutting each row
    // to the sphere's chord there would test fewer candidates, but its square
    // root and two roundings per row cost more than the tests they save.
    const int x_lo =
        static_cast<int>(std::floor((xi[0] - radius_ - origin_[0]) * inverse_edge_[0]));
    const int x_hi =
        static_cast<int>(std::floor((xi[0] + radius_ - origin_[0]) * inverse_edge_[0]));

    // The three slabs of cells on y and on z around the point, and the x
    // parts of a row (one, or up to three across a periodic end): worked out
    // once, not for each of the 9 rows.
    struct Slab {
        bool used;
        int cell;
        double gap2, shift;
    };
    Slab slabs[2][3];
    for (int axis = 1; axis <= 2; ++axis)
        for (int o = -1; o <= 1; ++o) {
            Slab& slab = slabs[axis - 1][o + 1];
            const bool on_axis = axis < dimension_ || o == 0;  // 2D: the one z slab
            const double g = axis < dimension_ ? gap(axis, ci[axis] + o) : 0.0;
            slab.cell = ci[axis] + o;
            slab.gap2 = g * g;
            slab.used = on_axis && wrap(axis, slab.cell, slab.shift);
        }
    struct Part {
        int first, last;
        double shift;
    };
    Part parts[3];
    int part_count = 0;
    if (!periodic_[0]) {
        const int lo = std::max(x_lo, 0), hi = std::min(x_hi, cells_[0] - 1);
        if (lo <= hi)
            parts[part_count++] = {lo, hi, 0.0};
    } else {
        // The part below 0 and the part past the end are the other end of the
        // row, seen through the period (2 radii and a cell are less than a
        // period of 3 radii, so the parts never overlap).
        if (x_lo < 0)
            parts[part_count++] = {x_lo + cells_[0], cells_[0] - 1, period_[0]};
        if (std::max(x_lo, 0) <= std::min(x_hi, cells_[0] - 1))
            parts[part_count++] = {std::max(x_lo, 0), std::min(x_hi, cells_[0] - 1), 0.0};
        if (x_hi >= cells_[0])
            parts[part_count++] = {0, x_hi - cells_[0], -period_[0]};
    }

    int count = 0;
    for (const Slab& z : slabs[1]) {
        if (!z.used)
            continue;
        for (const Slab& y : slabs[0]) {
            if (!y.used || reach2 - y.gap2 - z.gap2 <= 0)
                continue;  // off a closed end, or the whole row is out of reach
            const std::size_t row =
                (static_cast<std::size_t>(z.cell) * cells_[1] + y.cell) * cells_[0];
            for (int p = 0; p < part_count; ++p)
                runs[count++] = {cell_start_[row + parts[p].first],
                                 cell_start_[row + parts[p].last + 1],
                                 {parts[p].shift, y.shift, z.shift}};
        }
    }
    return count;
}

// The hot part of the search, in two loops per block of candidates: the
// distance tests, which the compiler vectorises (no branch, no dependence
// between candidates), then a branch-free compaction (every index is written,
// and the write position moves on only for a neighbour).
template <int Dimension, bool without_walls>
std::size_t CellList::write_from_runs(std::size_t i, const Run* runs, int count,
                                      std::vector<std::uint32_t>& storage, std::size_t used) const {
    std::size_t candidates = 0;
    for (int r = 0; r < count; ++r)
        candidates += runs[r].end - runs[r].begin;
    // Room for every candidate and one vector's overshoot. The storage only
    // grows (doubling), so that a step's search does not clear and refill it.
    const std::size_t room = used + candidates + write_slack;
    if (storage.size() < room)
        storage.resize(std::max(room, 2 * storage.size()));
    std::uint32_t* o = storage.data();
    const double* xs = sorted_position_[0].data();
    const double* ys = sorted_position_[1].data();
    const double* zs = sorted_position_[2].data();
    const std::uint32_t self_rank = rank_[i];
    const double xi = xs[self_rank], yi = ys[self_rank];
    const double zi = Dimension == 3 ? zs[self_rank] : 0.0;
    const double radius2 = radius2_;
#if defined(__AVX512F__) && defined(__AVX512VL__)
    // With AVX-512 (SWELL_NATIVE on a CPU that has it): eight tests at once,
    // and the indices of the near ones stored packed by one instruction.
    const __m512d vx = _mm512_set1_pd(xi), vy = _mm512_set1_pd(yi), vz = _mm512_set1_pd(zi);
    const __m512d vr2 = _mm512_set1_pd(radius2);
    for (int r = 0; r < count; ++r) {
        const Run& run = runs[r];
        const __m512d sx = _mm512_add_pd(vx, _mm512_set1_pd(run.shift[0]));
        const __m512d sy = _mm512_add_pd(vy, _mm512_set1_pd(run.shift[1]));
        const __m512d sz = _mm512_add_pd(vz, _mm512_set1_pd(run.shift[2]));
        for (std::size_t first = run.begin; first < run.end; first += 8) {
            const std::size_t length = std::min<std::size_t>(8, run.end - first);
            const __mmask8 in_run = static_cast<__mmask8>((1u << length) - 1u);
            const __m512d dx = _mm512_sub_pd(sx, _mm512_maskz_loadu_pd(in_run, xs + first));
            const __m512d dy = _mm512_sub_pd(sy, _mm512_maskz_loadu_pd(in_run, ys + first));
            __m512d r2 = _mm512_mul_pd(dx, dx);
            r2 = _mm512_fmadd_pd(dy, dy, r2);
            if constexpr (Dimension == 3) {
                const __m512d dz = _mm512_sub_pd(sz, _mm512_maskz_loadu_pd(in_run, zs + first));
                r2 = _mm512_fmadd_pd(dz, dz, r2);
            }
            __mmask8 near = _mm512_mask_cmp_pd_mask(in_run, r2, vr2, _CMP_LT_OQ);
            if constexpr (without_walls)
                near = _mm256_mask_cmpeq_epi32_mask(
                    near, _mm256_maskz_loadu_epi32(in_run, sorted_is_wall_.data() + first),
                    _mm256_setzero_si256());
            if (self_rank >= first && self_rank < first + 8)
                near = static_cast<__mmask8>(near & ~(1u << (self_rank - first)));
            // Packed in a register and stored whole (the storage has the slack):
            // a compress straight to memory is several times slower.
            const __m256i index = _mm256_maskz_loadu_epi32(in_run, sorted_.data() + first);
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(o + used),
                                _mm256_maskz_compress_epi32(near, index));
            used += static_cast<std::size_t>(__builtin_popcount(near));
        }
    }
#else
    constexpr std::size_t block = 64;
    alignas(64) std::uint32_t near[block];
    const std::uint32_t* is_wall = sorted_is_wall_.data();
    for (int r = 0; r < count; ++r) {
        const Run& run = runs[r];
        const double sx = xi + run.shift[0], sy = yi + run.shift[1], sz = zi + run.shift[2];
        for (std::size_t first = run.begin; first < run.end; first += block) {
            // Pointers and size_t counters: with 32-bit indices the compiler
            // cannot prove the loads contiguous and falls back to single loads.
            const std::size_t length = std::min<std::size_t>(block, run.end - first);
            const double* px = xs + first;
            const double* py = ys + first;
            const double* pz = zs + first;
            for (std::size_t t = 0; t < length; ++t) {
                const double dx = sx - px[t], dy = sy - py[t];
                double r2 = dx * dx + dy * dy;
                if constexpr (Dimension == 3) {
                    const double dz = sz - pz[t];
                    r2 += dz * dz;
                }
                near[t] = r2 < radius2 ? 1u : 0u;
                if constexpr (without_walls)
                    near[t] &= 1u - is_wall[first + t];
            }
            const std::uint32_t* index = sorted_.data() + first;
            const std::size_t self = self_rank - first;  // wraps to huge when not in this block
            for (std::size_t t = 0; t < length; ++t) {
                o[used] = index[t];
                used += near[t] & static_cast<std::uint32_t>(t != self);
            }
        }
    }
#endif
    return used;
}

std::size_t CellList::write_neighbours(std::size_t i, std::vector<std::uint32_t>& storage,
                                       std::size_t used, bool without_walls) const {
    Run runs[27];
    const int count = runs_around(i, runs);
    if (without_walls) {
        // Most of a 3D tank's wall points are dry at any time: their row,
        // walls left out, is empty, and its distance tests can be skipped.
        std::uint32_t others = 0;
        for (int r = 0; r < count; ++r)
            others += (runs[r].end - runs[r].begin) -
                      (walls_before_[runs[r].end] - walls_before_[runs[r].begin]);
        if (others == 0)
            return used;
    }
    if (dimension_ == 3)
        return without_walls ? write_from_runs<3, true>(i, runs, count, storage, used)
                             : write_from_runs<3, false>(i, runs, count, storage, used);
    return without_walls ? write_from_runs<2, true>(i, runs, count, storage, used)
                         : write_from_runs<2, false>(i, runs, count, storage, used);
}

void CellList::append_neighbours(std::size_t i, std::vector<std::uint32_t>& out) const {
    out.resize(write_neighbours(i, out, out.size()));
}

}  // namespace swell
