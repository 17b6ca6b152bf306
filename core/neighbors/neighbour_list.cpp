#include "neighbors/neighbour_list.hpp"

#include <algorithm>

namespace swell {

namespace {
// Points per block of the parallel search; each block fills its own buffer.
constexpr std::size_t block_size = 512;
}  // namespace

void NeighbourList::build(const CellList& cells, const ParticleStore& particles,
                          const std::array<bool, kind_count>& rows) {
    const std::size_t n = particles.size();
    const Kind* kind = particles.kind();
    image_ = cells.image();
    row_.resize(n);
    length_.resize(n);
    first_pair_.resize(n);
    const std::size_t blocks = (n + block_size - 1) / block_size;
    if (block_buffers_.size() < blocks)
        block_buffers_.resize(blocks);

    // Each block lists its rows into its own buffer (no sharing between
    // threads); the rows' starts are set once the buffer has stopped growing.
    const std::ptrdiff_t block_count = static_cast<std::ptrdiff_t>(blocks);
    std::size_t pairs = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : pairs)
    for (std::ptrdiff_t b = 0; b < block_count; ++b) {
        std::vector<std::uint32_t>& buffer = block_buffers_[static_cast<std::size_t>(b)];
        const std::size_t first = static_cast<std::size_t>(b) * block_size;
        const std::size_t last = std::min(n, first + block_size);
        std::size_t used = 0;  // the buffer's size is its capacity: past `used` is scratch
        for (std::size_t i = first; i < last; ++i) {
            const std::size_t before = used;
            if (rows[static_cast<int>(kind[i])])
                used = cells.write_neighbours(i, buffer, used);
            length_[i] = static_cast<std::uint32_t>(used - before);
        }
        const std::uint32_t* start = buffer.data();
        for (std::size_t i = first; i < last; ++i) {
            row_[i] = start;
            start += length_[i];
        }
        pairs += used;
    }
    pairs_ = pairs;

    // Rows are numbered in point order; a short serial pass (one add per point).
    std::size_t next = 0;
    for (std::size_t i = 0; i < n; ++i) {
        first_pair_[i] = next;
        next += length_[i];
    }
}

}  // namespace swell
