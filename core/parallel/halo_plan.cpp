#include "parallel/halo_plan.hpp"

#include <algorithm>
#include <cmath>

namespace swell {

namespace {
// The gap from coordinate v to [lo, hi) on one axis (0 inside).
double gap(double v, double lo, double hi) {
    return std::max({lo - v, 0.0, v - hi});
}
}  // namespace

double distance_to(const Subdomain& box, const Eigen::Vector3d& x, int dimension,
                   const std::array<double, 3>& period) {
    double squared = 0;
    for (int a = 0; a < dimension; ++a) {
        double g = gap(x[a], box.min[a], box.max[a]);
        if (period[a] > 0)
            g = std::min({g, gap(x[a] - period[a], box.min[a], box.max[a]),
                          gap(x[a] + period[a], box.min[a], box.max[a])});
        squared += g * g;
    }
    return std::sqrt(squared);
}

HaloPlan plan_halo(const Decomposition& decomposition, int rank, const double* const x[3],
                   int dimension, double radius, const std::array<double, 3>& period) {
    const int ranks = static_cast<int>(decomposition.boxes.size());
    HaloPlan plan;
    plan.sends.resize(static_cast<std::size_t>(ranks));
    for (std::size_t i = 0; i < decomposition.owner.size(); ++i) {
        if (decomposition.owner[i] != rank)
            continue;
        const Eigen::Vector3d p(x[0][i], x[1][i], dimension == 3 ? x[2][i] : 0.0);
        for (int r = 0; r < ranks; ++r)
            if (r != rank && distance_to(decomposition.boxes[static_cast<std::size_t>(r)], p,
                                         dimension, period) <= radius)
                plan.sends[static_cast<std::size_t>(r)].push_back(static_cast<std::uint32_t>(i));
    }
    return plan;
}

std::vector<std::vector<std::uint32_t>> plan_migration(const Decomposition& decomposition, int rank,
                                                       const double* const x[3], int dimension,
                                                       std::size_t n) {
    std::vector<std::vector<std::uint32_t>> leaving(decomposition.boxes.size());
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d p(x[0][i], x[1][i], dimension == 3 ? x[2][i] : 0.0);
        const int owner = decomposition.owner_of(p);
        if (owner != rank)
            leaving[static_cast<std::size_t>(owner)].push_back(static_cast<std::uint32_t>(i));
    }
    return leaving;
}

}  // namespace swell
