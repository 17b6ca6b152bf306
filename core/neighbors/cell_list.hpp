// Cell-linked lists: points binned into cells, so that every neighbour of a
// point (closer than the support radius) lies in a few cells around its own.
// Building costs O(N) (a counting sort); a periodic axis wraps its cells.
//
// Cells are one radius deep along y and z but a quarter radius along x, and
// numbered with x fastest. The cells of a row along x are then one contiguous
// run of the cell order, and a search cuts the 9 rows around a point (3 in
// 2D) to the x cells within one radius of it, skipping rows the sphere of the
// radius does not reach: by the geometry (8.1 rows of 2.25 radii on average)
// about 70% of the candidates of the classic 27 cells of one radius, most of
// which lie outside the support. (Cutting each row to the sphere's chord
// there tests fewer, but its root and roundings per row cost more than they
// save.) Positions are copied in cell order, so the distance tests read
// memory in sequence.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "machine/memory_budget.hpp"
#include "swell/domain.hpp"
#include "swell/particle_store.hpp"

namespace swell {

// r_i - r_j on periodic axes: the nearest image (periods of at least three
// support radii, so there is only one image within the support).
// In the precision of the sums that use it (double; float for the
// single-precision pair sums, from in<float>()).
template <class Real>
struct MinimumImageOf {
    // inverse = 0 on a closed axis, so that apply() has no branch (the pair
    // loops vectorise) and leaves that axis alone: nearbyint(0) = 0.
    Real period[3] = {0, 0, 0}, inverse[3] = {0, 0, 0};

    void apply(Real& dx, Real& dy, Real& dz) const {
        dx -= period[0] * std::nearbyint(dx * inverse[0]);
        dy -= period[1] * std::nearbyint(dy * inverse[1]);
        dz -= period[2] * std::nearbyint(dz * inverse[2]);
    }

    // The same image in another precision.
    template <class Other>
    MinimumImageOf<Other> in() const {
        MinimumImageOf<Other> m;
        for (int d = 0; d < 3; ++d) {
            m.period[d] = static_cast<Other>(period[d]);
            m.inverse[d] = static_cast<Other>(inverse[d]);
        }
        return m;
    }
};
using MinimumImage = MinimumImageOf<double>;

// Cells per support radius along x (a quarter radius each); one along y and z.
inline constexpr int x_cells_per_radius = 4;
// The most cells a build may make is max_cells (machine/memory_budget.hpp):
// their numbers and offsets are 32-bit.

// Whether a periodic axis of length `period` holds 3 support radii: with
// fewer, a neighbour would be found through two images. build() refuses such
// an axis; the simulation's set-up refuses the scene first, as bad input.
inline bool period_holds_three_radii(double period, double radius) {
    // The slack accepts a period written as exactly 3 radii in decimals
    // (0.6 / 0.2 = 2.9999999999999996).
    return std::floor(period / radius + 1e-9) >= 3;
}

// The cells a build makes for points spread over `extent` (each axis's
// length), in doubles: the scene's memory estimate counts them before any
// exist (4 bytes each, the cell table).
double cells_over(const Eigen::Vector3d& extent, int dimension, double radius);

class CellList {
  public:
    // Bins every point of `particles`. Non-periodic axes span the points'
    // bounding box; periodic axes span the domain and must be at least 3
    // radii long (throws std::runtime_error otherwise).
    void build(const ParticleStore& particles, const Domain& domain, double radius);

    // Appends to `out` every point j != i within `radius` of point i, in cell
    // order. Reads the positions as they were at build(): call it between a
    // build and the next move of the points.
    void append_neighbours(std::size_t i, std::vector<std::uint32_t>& out) const;

    // The same into `storage`, of which the first `used` entries are kept and
    // the rest is scratch (its size is a capacity, grown as needed, never
    // shrunk): returns the new count of entries in use. What the search loop
    // calls, so that a buffer reused every step is not cleared and refilled.
    // With without_walls, wall points are left out (a wall's row: see
    // NeighbourList::build).
    std::size_t write_neighbours(std::size_t i, std::vector<std::uint32_t>& storage,
                                 std::size_t used, bool without_walls = false) const;

    // The points in cell order: the permutation that makes the store's memory
    // follow space (ParticleStore::permute), so neighbours sit close in memory.
    const std::vector<std::uint32_t>& cell_order() const { return sorted_; }

    // Renumbers the bins after the store was permuted into cell_order(): the
    // same state a build() of the permuted store gives, without binning again.
    void follow_cell_order();

    MinimumImage image() const {
        MinimumImage m;
        for (int d = 0; d < 3; ++d) {
            m.period[d] = periodic_[d] ? period_[d] : 0.0;
            m.inverse[d] = periodic_[d] ? 1.0 / period_[d] : 0.0;
        }
        return m;
    }
    int dimension() const { return dimension_; }
    std::size_t cell_count() const { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }

  private:
    // A contiguous run [begin, end) of the cell order, and the shift that
    // brings its points to their minimum image next to the searching point.
    struct Run {
        std::uint32_t begin, end;
        double shift[3];
    };
    // The runs around point i; returns how many (at most 27).
    int runs_around(std::size_t i, Run* runs) const;
    template <int Dimension, bool without_walls>
    std::size_t write_from_runs(std::size_t i, const Run* runs, int count,
                                std::vector<std::uint32_t>& storage, std::size_t used) const;
    // Entries past the last neighbour that a search may write (a whole vector
    // of indices is stored where only some are neighbours).
    static constexpr std::size_t write_slack = 16;

    int dimension_ = 3;
    double radius_ = 0, radius2_ = 0;
    std::array<int, 3> cells_{1, 1, 1};
    std::array<double, 3> origin_{0, 0, 0}, edge_{0, 0, 0}, inverse_edge_{0, 0, 0},
        period_{0, 0, 0};
    std::array<bool, 3> periodic_{false, false, false};
    std::vector<std::uint32_t> cell_of_;          // scratch of build(): each point's cell
    std::vector<std::uint32_t> cell_start_;       // per cell, into sorted_
    std::vector<std::uint32_t> sorted_;           // point indices ordered by cell
    std::vector<std::uint32_t> rank_;             // per point, its place in sorted_
    std::vector<std::uint32_t> fill_;             // scratch of build(), kept to avoid allocating
    std::array<std::vector<double>, 3> wrapped_;  // scratch of build(): positions wrapped
    std::array<std::vector<double>, 3> sorted_position_;  // the same in cell order
    // In cell order, 1 for a wall point and 0 for any other (32 bits: one
    // AVX-512 load and compare per 8 candidates, as their indices).
    std::vector<std::uint32_t> sorted_is_wall_;
    // walls_before_[k]: the wall points among the first k of the cell order,
    // so that a run's walls are counted in two reads: a wall point with
    // nothing but walls around it (a dry floor, the lid) gets its empty row
    // without a distance test.
    std::vector<std::uint32_t> walls_before_;
};

}  // namespace swell
