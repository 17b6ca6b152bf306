#include "geometry/tank.hpp"

#include <stdexcept>
#include <string>

#include "geometry/lattice.hpp"

namespace swell {

namespace {
// The inner box as the lattice fills it: a whole number of spacings from inner_min.
Eigen::Vector3d lattice_max(const Eigen::Vector3d& inner_min, const Eigen::Vector3d& inner_max,
                            double spacing, int dimension) {
    Eigen::Vector3d top = inner_min;
    for (int d = 0; d < dimension; ++d)
        top[d] += spacing * cells_along(inner_max[d] - inner_min[d], spacing);
    return top;
}
}  // namespace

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

std::vector<WallRegion> tank_wall_regions(const Eigen::Vector3d& inner_min,
                                          const Eigen::Vector3d& inner_max, double spacing,
                                          int layers, bool open_top, int dimension,
                                          const std::string& name) {
    const Eigen::Vector3d lo = inner_min;
    const Eigen::Vector3d hi = lattice_max(inner_min, inner_max, spacing, dimension);
    const double thickness = layers * spacing;
    const int top = dimension - 1;
    // The walls' outer box.
    Eigen::Vector3d outer_lo = Eigen::Vector3d::Zero(), outer_hi = Eigen::Vector3d::Zero();
    for (int d = 0; d < dimension; ++d) {
        outer_lo[d] = lo[d] - thickness;
        outer_hi[d] = hi[d] + thickness;
    }
    if (open_top)
        outer_hi[top] = hi[top];
    std::vector<WallRegion> regions;
    auto add = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        regions.push_back(WallRegion{name, a, b});
    };
    // Floor, and roof when closed: the whole outer box across.
    {
        Eigen::Vector3d a = outer_lo, b = outer_hi;
        b[top] = lo[top];
        add(a, b);
        if (!open_top) {
            a[top] = hi[top];
            b[top] = outer_hi[top];
            add(a, b);
        }
    }
    // Sides between floor and top: along axis `side`, across the outer box
    // for the side axes after it and the inner box for those before it
    // (whose slabs already hold the corners).
    for (int side = 0; side < top; ++side)
        for (int end = 0; end < 2; ++end) {
            Eigen::Vector3d a = outer_lo, b = outer_hi;
            a[top] = lo[top];
            b[top] = hi[top];
            for (int other = 0; other < side; ++other) {
                a[other] = lo[other];
                b[other] = hi[other];
            }
            if (end == 0) {
                a[side] = outer_lo[side];
                b[side] = lo[side];
            } else {
                a[side] = hi[side];
                b[side] = outer_hi[side];
            }
            add(a, b);
        }
    return regions;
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
