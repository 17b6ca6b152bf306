// The two feet of the paper's surfer (section 2.3): a weight W split between
// two body-fixed contact points, T W on the first and (1 - T) W on the second,
// along a fixed direction. Shared by the controllers of this library.
#pragma once

#include <vector>

#include <swell/swell.hpp>

namespace swell::plugins {

struct SurferFeet {
    double weight = 10;  // W [N]
    Eigen::Vector3d first =
        Eigen::Vector3d(0, -0.03, -0.4);  // r_c1, body frame, from the centre of mass
    Eigen::Vector3d second = Eigen::Vector3d(0, -0.03, 0.4);  // r_c2
    Eigen::Vector3d direction = Eigen::Vector3d(0, -1, 0);    // unit vector of the forces

    // Parameters shared by the controllers: weight, contact points, direction.
    static void declare(std::vector<ParameterSpec>& parameters);
    // Reads them; the direction defaults to the scene's gravity.
    SurferFeet(const Parameters& p, const PluginContext& context);
    std::vector<PointForce> forces(double share) const;
};

}  // namespace swell::plugins
