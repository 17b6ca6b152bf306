// Which points each rank must send to which: the halo.
//
// A rank computes the rates of the points it owns; their neighbours within
// the kernel's support may lie in another rank's box. So every point within
// one support radius of another rank's box is sent to that rank each step
// (its copy there is a halo point: read, never stepped). Across a periodic
// seam distance is taken to the nearest image, so a box at one end of a
// periodic axis receives the points at the other end (docs/parallel.md).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "parallel/coordinate_bisection.hpp"

namespace swell {

struct HaloPlan {
    // sends[r]: the points this rank sends to rank r, in increasing index.
    std::vector<std::vector<std::uint32_t>> sends;
};

// For the points owned by `rank` (decomposition.owner), those within
// `radius` of each other rank's box; `period[a]` > 0 makes axis a periodic
// with that length.
HaloPlan plan_halo(const Decomposition& decomposition, int rank, const double* const x[3],
                   int dimension, double radius, const std::array<double, 3>& period);

// For the points `rank` holds (x, n of them), those whose position has left
// its box: leaving[r] lists, in increasing index, the points rank r owns now
// (Decomposition::owner_of), after the drift and any periodic wrap. They
// migrate: their columns travel to r and leave this rank's store.
std::vector<std::vector<std::uint32_t>> plan_migration(const Decomposition& decomposition, int rank,
                                                       const double* const x[3], int dimension,
                                                       std::size_t n);

// The distance from x to the box, each axis taken to its nearest periodic image.
double distance_to(const Subdomain& box, const Eigen::Vector3d& x, int dimension,
                   const std::array<double, 3>& period);

}  // namespace swell
