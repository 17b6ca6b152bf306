// The simulation box: where points may be, and which axes wrap around.
#pragma once

#include <array>

#include <Eigen/Core>

namespace swell {

struct Domain {
    int dimension = 3;
    Eigen::Vector3d min = Eigen::Vector3d::Zero();  // unused components are 0 in 2D
    Eigen::Vector3d max = Eigen::Vector3d::Zero();
    std::array<bool, 3> periodic{false, false, false};

    double length(int axis) const { return max[axis] - min[axis]; }
    bool contains(const Eigen::Vector3d& p) const {
        for (int d = 0; d < dimension; ++d)
            if (p[d] < min[d] || p[d] > max[d])
                return false;
        return true;
    }
};

}  // namespace swell
