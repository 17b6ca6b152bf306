#include "geometry/lattice_range.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/lattice.hpp"

namespace swell {

double LatticeRange::inside(double a, double b) const {
    // k with a <= origin + spacing (k + 1/2) <= b, a billionth of a spacing
    // of slack for the rounding of positions computed the same way.
    const double slack = 1e-9;
    const double lo = std::max(first, std::ceil((a - origin) / spacing - 0.5 - slack));
    const double hi = std::min(end, std::floor((b - origin) / spacing - 0.5 + slack) + 1);
    return hi > lo ? hi - lo : 0.0;
}

std::array<LatticeRange, 3> box_lattice(const Eigen::Vector3d& min, const Eigen::Vector3d& max,
                                        double spacing, int dimension) {
    std::array<LatticeRange, 3> ranges;
    for (int d = 0; d < 3; ++d) {
        ranges[d].spacing = spacing;
        if (d < dimension) {
            ranges[d].origin = min[d];
            ranges[d].end = cells_along(max[d] - min[d], spacing);
        } else {  // the one layer of a 2D scene, centred on 0
            ranges[d].origin = -0.5 * spacing;
            ranges[d].end = 1;
        }
    }
    return ranges;
}

double lattice_points(const std::array<LatticeRange, 3>& ranges) {
    const double n[3] = {ranges[0].count(), ranges[1].count(), ranges[2].count()};
    // 0 along one axis is no point, even against an infinity along another.
    if (n[0] == 0 || n[1] == 0 || n[2] == 0)
        return 0;
    return n[0] * n[1] * n[2];
}

double lattice_points_inside(const std::array<LatticeRange, 3>& ranges, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, int dimension) {
    double n[3] = {ranges[0].count(), ranges[1].count(), ranges[2].count()};
    for (int d = 0; d < dimension; ++d)
        n[d] = ranges[d].inside(a[d], b[d]);
    if (n[0] == 0 || n[1] == 0 || n[2] == 0)
        return 0;
    return n[0] * n[1] * n[2];
}

}  // namespace swell
