#include "geometry/tank.hpp"

#include <stdexcept>
#include <string>

#include "geometry/lattice.hpp"

namespace swell {

std::vector<Eigen::Vector3d> tank_walls(const Eigen::Vector3d& inner_min,
                                        const Eigen::Vector3d& inner_max, double spacing,
                                        int layers, bool open_top, int dimension) {
    int n[3] = {1, 1, 1}, lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
    double all = 1;  // the points of the box walls and inside together, before any cast
    for (int d = 0; d < dimension; ++d)
        all *= cells_along(inner_max[d] - inner_min[d], spacing) + 2.0 * layers;
    if (all > 4294967296.0)
        throw std::length_error("a tank of " + std::to_string(all) + " lattice points");
    for (int d = 0; d < dimension; ++d) {
        n[d] = static_cast<int>(cells_along(inner_max[d] - inner_min[d], spacing));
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

TankLattice tank_lattice(const Eigen::Vector3d& inner_min, const Eigen::Vector3d& inner_max,
                         double spacing, int layers, bool open_top, int dimension) {
    TankLattice t;
    t.inner = box_lattice(inner_min, inner_max, spacing, dimension);
    t.outer = t.inner;
    for (int d = 0; d < dimension; ++d) {
        t.outer[d].first = -layers;
        t.outer[d].end = t.inner[d].end + layers;
    }
    if (open_top)
        t.outer[dimension - 1].end = t.inner[dimension - 1].end;
    return t;
}

}  // namespace swell
