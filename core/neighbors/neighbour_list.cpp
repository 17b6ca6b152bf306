#include "neighbors/neighbour_list.hpp"

#include <algorithm>
#include <utility>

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
    first_pair_.resize(n + 1);
    const std::size_t blocks = (n + block_size - 1) / block_size;
    if (block_buffers_.size() < blocks)
        block_buffers_.resize(blocks);
    block_first_pair_.resize(blocks);

    // Each block lists its rows into its own buffer (no sharing between
    // threads), numbering its pairs from 0; the rows' starts are set once the
    // buffer has stopped growing.
    const std::ptrdiff_t block_count = static_cast<std::ptrdiff_t>(blocks);
#pragma omp parallel for schedule(dynamic, 1)
    for (std::ptrdiff_t b = 0; b < block_count; ++b) {
        std::vector<std::uint32_t>& buffer = block_buffers_[static_cast<std::size_t>(b)];
        const std::size_t first = static_cast<std::size_t>(b) * block_size;
        const std::size_t last = std::min(n, first + block_size);
        std::size_t used = 0;  // the buffer's size is its capacity: past `used` is scratch
        for (std::size_t i = first; i < last; ++i) {
            first_pair_[i] = used;
            if (rows[static_cast<int>(kind[i])])
                used = cells.write_neighbours(i, buffer, used, kind[i] == Kind::Wall);
        }
        for (std::size_t i = first; i < last; ++i)
            row_[i] = buffer.data() + first_pair_[i];
        block_first_pair_[static_cast<std::size_t>(b)] = used;
    }

    // The blocks' numberings joined into one: each block's pairs follow the
    // pairs of the blocks before it.
    std::size_t pairs = 0;
    for (std::size_t b = 0; b < blocks; ++b)
        pairs += std::exchange(block_first_pair_[b], pairs);  // count in, first pair out
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i)
        first_pair_[static_cast<std::size_t>(i)] +=
            block_first_pair_[static_cast<std::size_t>(i) / block_size];
    first_pair_[n] = pairs;
    pairs_ = pairs;
}

}  // namespace swell
