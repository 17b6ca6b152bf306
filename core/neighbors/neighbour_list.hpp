// The neighbours of every point that needs SPH sums, found once per step and
// read by every pair loop of that step (forces, body loads, continuity).
//
// Most of a cell list's work is the candidate test: with cells of one support
// radius, a 3D lattice at h = spacing has 216 candidates per point for 26
// neighbours. Doing that test once per step, not once per loop, and keeping
// only the indices (4 bytes a pair) is what makes the pair loops cheap; they
// recompute r_i - r_j from positions that sit close in memory once the store
// is in cell order (Simulation sorts it every few steps).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "neighbors/cell_list.hpp"
#include "swell/particle_store.hpp"

namespace swell {

class NeighbourList {
  public:
    // Lists the neighbours of every point whose kind has rows[kind] set
    // (others get an empty row), from `cells` as last built over `particles`.
    // A wall's row holds no other wall: no phase reads a wall-wall pair (the
    // extrapolated walls read only fluid; in continuity a wall-wall term
    // is (u_i - u_j) . grad W = 0 between walls that share their velocity, and
    // walls never move: DualSPHysics skips these pairs too). At a floor a
    // wall's neighbours are a third to a half walls.
    void build(const CellList& cells, const ParticleStore& particles,
               const std::array<bool, kind_count>& rows);

    // Point i's neighbours, in cell order (so every sum has a fixed order:
    // results do not depend on the number of threads).
    const std::uint32_t* begin(std::size_t i) const { return row_[i]; }
    const std::uint32_t* end(std::size_t i) const {
        return row_[i] + (first_pair_[i + 1] - first_pair_[i]);
    }

    // Pairs (i, j) listed, each pair counted once per row it is in.
    std::size_t pair_count() const { return pairs_; }

    // The place of point i's first pair in one numbering of all listed pairs,
    // row after row (0 to pair_count()): where a pair loop keeps a value per
    // pair for a later loop of the same step (pair k of row i is at
    // first_pair(i) + k).
    std::size_t first_pair(std::size_t i) const { return first_pair_[i]; }
    const MinimumImage& image() const { return image_; }

  private:
    // The rows stay in the buffer of the block of points that found them (one
    // per block, kept between steps): no copy into one array, which for 1e5
    // points of 120 neighbours would move 50 MB a step.
    std::vector<const std::uint32_t*> row_;  // per point, its first neighbour
    // Per point and one past the last, see first_pair(): row i is
    // first_pair_[i + 1] - first_pair_[i] long.
    std::vector<std::size_t> first_pair_;
    // Per block, scratch of build(): its pairs' count, then the number of its first pair.
    std::vector<std::size_t> block_first_pair_;
    std::vector<std::vector<std::uint32_t>> block_buffers_;
    std::size_t pairs_ = 0;
    MinimumImage image_;
};

}  // namespace swell
