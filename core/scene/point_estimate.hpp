// How many points a scene places before its first step, and the memory they
// take, counted from the resolved scene before anything is allocated: a
// scene too large for this machine is refused with the figures (exit 2) in
// `swell validate` as in `swell run`, instead of ending in std::bad_alloc.
//
// Counted: fluid blocks, wall blocks, tanks' walls (default layers as for a
// support of 2h, the shipped kernels'), bodies. Boundary conditions place
// their points at set-up (inflow layers, wall patches); the particle store
// checks those as they are added (ParticleStore::check_room_for).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "json/scene_source.hpp"

namespace swell {

struct PlacedPoints {
    std::string pointer;  // "/fluid/blocks/0"
    double points = 0;
};

struct PointEstimate {
    std::vector<PlacedPoints> placed;  // in the scene's order
    double points = 0;
    std::size_t columns = 0;  // of the particle store, as the run declares them
    double neighbours = 0;    // per point, within the support
    double bytes_per_point = 0;
    // The neighbour search's cells over the domain (its points spread over it).
    double cells = 0;
};

// `scene` is resolved (every default filled in) and consistent (boxes not inverted).
PointEstimate estimate_points(const nlohmann::json& scene, int dimension);

// Throws SceneError at /fluid/spacing, with the estimate and the machine's
// memory, when the scene's points would take more than the budget
// (machine/memory_budget.hpp).
void check_points_fit(const SceneSource& source, const nlohmann::json& scene, int dimension);

}  // namespace swell
