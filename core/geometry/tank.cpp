#include "geometry/tank.hpp"

#include <algorithm>
#include <cmath>

namespace swell {

std::vector<Eigen::Vector3d> tank_walls(const Eigen::Vector3d& inner_min,
                                        const Eigen::Vector3d& inner_max, double spacing,
                                        int layers, bool open_top, int dimension) {
    int n[3] = {1, 1, 1}, lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
    for (int d = 0; d < dimension; ++d) {
        n[d] = std::max(
            0, static_cast<int>(std::floor((inner_max[d] - inner_min[d]) / spacing + 1e-9)));
        lo[d] = -layers;
        hi[d] = n[d] + layers;
    }
    const int top = dimension - 1;
    if (open_top)
        hi[top] = n[top];
    std::vector<Eigen::Vector3d> points;
    for (int k = lo[2]; k < hi[2]; ++k)
        for (int j = lo[1]; j < hi[1]; ++j)
            for (int i = lo[0]; i < hi[0]; ++i) {
                const int index[3] = {i, j, k};
                bool inside = true;
                for (int d = 0; d < dimension; ++d)
                    inside = inside && index[d] >= 0 && index[d] < n[d];
                if (inside)
                    continue;
                Eigen::Vector3d p = Eigen::Vector3d::Zero();
                for (int d = 0; d < dimension; ++d)
                    p[d] = inner_min[d] + spacing * (index[d] + 0.5);
                points.push_back(p);
            }
    return points;
}

}  // namespace swell
