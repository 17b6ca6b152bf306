// Boxes filled with points on a cubic lattice.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace swell {

// Cells of `spacing` that fit in `extent`: floor(extent / spacing), at least
// 0, with a small slack so that 0.18 / 0.02 = 8.999999... keeps its layer. A
// double, so that a scene asking for 1e20 of them is counted, not overflowed.
double cells_along(double extent, double spacing);

// Points at min + spacing * (k + 1/2) along each axis, for every k that keeps
// the point's cell inside [min, max]. A box whose side is a whole number of
// spacings gets exactly side/spacing points along it; z is ignored in 2D.
// Throws std::length_error for more than 2^32 points (the scene loader refuses
// such scenes first, with figures: scene/point_estimate.hpp).
std::vector<Eigen::Vector3d> fill_box(const Eigen::Vector3d& min, const Eigen::Vector3d& max,
                                      double spacing, int dimension);

}  // namespace swell
