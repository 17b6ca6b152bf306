// The points of a lattice along one axis, origin + spacing (k + 1/2) for k
// in [first, end), counted in doubles: what the scene checks use to count and
// place a block's, a tank's or a body's points before any is made (a scene
// may ask for 1e20 of them).
#pragma once

#include <array>

#include <Eigen/Core>

namespace swell {

struct LatticeRange {
    double origin = 0, spacing = 1;
    double first = 0, end = 0;  // k in [first, end)

    double count() const { return end > first ? end - first : 0.0; }
    double low() const { return origin + spacing * (first + 0.5); }  // the first point
    double high() const { return origin + spacing * (end - 0.5); }   // the last point
    // How many of the points lie in [a, b] (a point on a face is inside).
    double inside(double a, double b) const;
};

// A box's points along each axis as fill_box() places them (2D: z holds one).
std::array<LatticeRange, 3> box_lattice(const Eigen::Vector3d& min, const Eigen::Vector3d& max,
                                        double spacing, int dimension);

// The product of the counts: how many points the ranges make together.
double lattice_points(const std::array<LatticeRange, 3>& ranges);

// How many of them lie in the box [a, b].
double lattice_points_inside(const std::array<LatticeRange, 3>& ranges, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, int dimension);

}  // namespace swell
