// Mass properties of a rigid body made of boxes: mass, centre of mass, and the
// inertia tensor with its principal axes, from the geometry (not the points).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace swell {

struct Box {
    Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
};

struct MassProperties {
    double mass = 0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the centre, space frame
    // The body frame: the scene's axes when the inertia is diagonal in them
    // (boxes aligned with the axes), else the eigenvectors (ascending moments).
    Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();
    Eigen::Matrix3d principal_axes =
        Eigen::Matrix3d::Identity();  // columns, a right-handed rotation
};

// Boxes must not overlap. In 2D a box is a prism of unit depth along z (mass
// per metre of depth), so J_3 is the in-plane moment and z stays a principal
// axis: a 2D body only turns about z.
MassProperties box_mass_properties(const std::vector<Box>& boxes, double density, int dimension);

}  // namespace swell
