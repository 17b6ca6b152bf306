// The walls of a tank: layers of points around an inner box, on the same
// lattice as a fluid block that fills the inner box.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "geometry/lattice_range.hpp"
#include "swell/domain.hpp"

namespace swell {

// Points at inner_min + spacing (k + 1/2) for k from -layers to n + layers - 1
// along every axis (n = the inner box's side in spacings), minus those inside
// the inner box; with open_top, minus those above the inner box along the last
// axis (y in 2D, z in 3D) as well. Throws std::length_error past 2^32 points
// (the scene loader refuses such scenes first, with figures).
std::vector<Eigen::Vector3d> tank_walls(const Eigen::Vector3d& inner_min,
                                        const Eigen::Vector3d& inner_max, double spacing,
                                        int layers, bool open_top, int dimension);

// The solid boxes those points fill, named `name`: the floor (along the last
// axis, under the whole tank) and one slab beyond each side, none
// overlapping another, so that a point entering the walls enters one box.
std::vector<WallRegion> tank_wall_regions(const Eigen::Vector3d& inner_min,
                                          const Eigen::Vector3d& inner_max, double spacing,
                                          int layers, bool open_top, int dimension,
                                          const std::string& name);
// The same walls as lattice ranges, for counting and placing them before they
// are made: the walls are the points of `outer` (walls and inside together)
// that are not points of `inner` (the inside; the same lattice).
struct TankLattice {
    std::array<LatticeRange, 3> outer, inner;
};
TankLattice tank_lattice(const Eigen::Vector3d& inner_min, const Eigen::Vector3d& inner_max,
                         double spacing, int layers, bool open_top, int dimension);

}  // namespace swell
