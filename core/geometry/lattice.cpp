#include "geometry/lattice.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace swell {

double cells_along(double extent, double spacing) {
    const double n = std::floor(extent / spacing + 1e-9);
    return n > 0 ? n : 0.0;  // also for NaN
}

std::vector<Eigen::Vector3d> fill_box(const Eigen::Vector3d& min, const Eigen::Vector3d& max,
                                      double spacing, int dimension) {
    double cells[3] = {1, 1, 1};
    for (int d = 0; d < dimension; ++d)
        cells[d] = cells_along(max[d] - min[d], spacing);
    // Counted before any cast: a box one spacing thin along y may be 1e12 long along x.
    if (cells[0] == 0 || cells[1] == 0 || cells[2] == 0)
        return {};
    if (cells[0] * cells[1] * cells[2] > 4294967296.0)
        throw std::length_error("a box of " + std::to_string(cells[0] * cells[1] * cells[2]) +
                                " lattice points");
    const int n[3] = {static_cast<int>(cells[0]), static_cast<int>(cells[1]),
                      static_cast<int>(cells[2])};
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
