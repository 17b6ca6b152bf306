// Boxes filled with points on a cubic lattice.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace swell {

// Points at min + spacing * (k + 1/2) along each axis, for every k that keeps
// the point's cell inside [min, max]. A box whose side is a whole number of
// spacings gets exactly side/spacing points along it; z is ignored in 2D.
std::vector<Eigen::Vector3d> fill_box(const Eigen::Vector3d& min, const Eigen::Vector3d& max,
                                      double spacing, int dimension);

}  // namespace swell
