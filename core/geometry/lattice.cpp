#include "geometry/lattice.hpp"

#include <algorithm>
#include <cmath>

namespace swell {

std::vector<Eigen::Vector3d> fill_box(const Eigen::Vector3d& min, const Eigen::Vector3d& max,
                                      double spacing, int dimension) {
    int n[3] = {1, 1, 1};
    for (int d = 0; d < dimension; ++d)
        // The small slack keeps 0.18/0.02 = 8.999999... from losing a layer.
        n[d] = std::max(0, static_cast<int>(std::floor((max[d] - min[d]) / spacing + 1e-9)));
    std::vector<Eigen::Vector3d> points;
    points.reserve(static_cast<std::size_t>(n[0]) * n[1] * n[2]);
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
                Eigen::Vector3d p = Eigen::Vector3d::Zero();
                const int index[3] = {i, j, k};
                for (int d = 0; d < dimension; ++d)
                    p[d] = min[d] + spacing * (index[d] + 0.5);
                points.push_back(p);
            }
    return points;
}

}  // namespace swell
