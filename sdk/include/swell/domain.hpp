// The simulation box: where points may be, which axes wrap around, and
// where solid walls stand.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace swell {

// A solid wall: the box that a layer of wall points fills. Whoever places
// wall points (a tank, a /walls box, a wall_patch) declares the box, so that
// the core can count the fluid points that cross into it (a leak: series.csv
// has a column per name) and keep rigid bodies out of it. Along a periodic
// axis the box is seen in the wrapped coordinates of the domain.
struct WallRegion {
    std::string name;  // names the wall in outputs, e.g. "tank_0", "boundaries_2"
    Eigen::Vector3d min = Eigen::Vector3d::Zero();  // unused components are 0 in 2D
    Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

struct Domain {
    int dimension = 3;
    Eigen::Vector3d min = Eigen::Vector3d::Zero();  // unused components are 0 in 2D
    Eigen::Vector3d max = Eigen::Vector3d::Zero();
    std::array<bool, 3> periodic{false, false, false};
    // Several boxes may share a name (a tank is a floor and its sides).
    std::vector<WallRegion> walls;

    double length(int axis) const { return max[axis] - min[axis]; }
    bool contains(const Eigen::Vector3d& p) const {
        for (int d = 0; d < dimension; ++d)
            if (p[d] < min[d] || p[d] > max[d])
                return false;
        return true;
    }
};

}  // namespace swell
