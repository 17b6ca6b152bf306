#include "neighbors/cell_list.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace swell {

void CellList::build(const ParticleStore& particles, const Domain& domain, double radius) {
    dimension_ = particles.dimension();
    radius_ = radius;
    radius2_ = radius * radius;
    const std::size_t n = particles.size();
    ConstVectorColumns x = particles.vector("position");
    cells_ = {1, 1, 1};
    for (int d = 0; d < dimension_; ++d) {
        periodic_[d] = domain.periodic[d];
        double lo, hi;
        if (periodic_[d]) {
            lo = domain.min[d];
            hi = domain.max[d];
            period_[d] = hi - lo;
            // The slack accepts a period written as exactly 3 radii in decimals
            // (0.6 / 0.2 = 2.9999999999999996); the cell edge is then short of
            // the radius by at most 1e-9 of it, which no lattice can exploit.
            cells_[d] = static_cast<int>(std::floor(period_[d] / radius + 1e-9));
            // With fewer than 3 cells a neighbour cell would be visited twice.
            if (cells_[d] < 3)
                throw std::runtime_error(
                    "periodic axis " + std::to_string(d) + " is " +
                    nlohmann::json(period_[d]).dump() + " long, less than 3 support radii (" +
                    nlohmann::json(3 * radius).dump() + "): enlarge the domain");
        } else {
            lo = std::numeric_limits<double>::max();
            hi = std::numeric_limits<double>::lowest();
            for (std::size_t i = 0; i < n; ++i) {
                lo = std::min(lo, x.c[d][i]);
                hi = std::max(hi, x.c[d][i]);
            }
            if (n == 0)
                lo = hi = 0;
            cells_[d] = std::max(1, static_cast<int>(std::floor((hi - lo) / radius)) + 1);
        }
        origin_[d] = lo;
        // Periodic: cells a little larger than the radius so that they tile the period exactly.
        inverse_edge_[d] = periodic_[d] ? cells_[d] / period_[d] : 1.0 / radius;
    }
    const std::size_t total = static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2];
    if (total > std::numeric_limits<std::uint32_t>::max() / 2)
        throw std::runtime_error(
            "too many cells for the neighbour search: the points spread over " +
            std::to_string(total) + " cells (is a point far outside the domain?)");
    cell_of_.resize(n);
    cell_start_.assign(total + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        int c[3] = {0, 0, 0};
        for (int d = 0; d < dimension_; ++d)
            c[d] = coordinate(x.c[d][i], d);
        const std::uint32_t cell = static_cast<std::uint32_t>(
            (static_cast<std::size_t>(c[2]) * cells_[1] + c[1]) * cells_[0] + c[0]);
        cell_of_[i] = cell;
        ++cell_start_[cell + 1];
    }
    for (std::size_t c = 0; c < total; ++c)
        cell_start_[c + 1] += cell_start_[c];
    sorted_.resize(n);
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
        sorted_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace swell
