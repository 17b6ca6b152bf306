// Every thing a scene places, checked against its domain before anything is
// made: fluid blocks, wall blocks, tanks, bodies and pressure probes. (The
// boundary conditions' rectangles are checked by the plugins, which know what
// they mean: plugins/boundaries/domain_face.cpp.)
//
// What cannot be meant is refused (SceneError, exit 2):
//  - a fluid block with no point in the domain, and one with points outside
//    a domain that no boundary condition opens (the scene has none): the run
//    would stop at its first step;
//  - a wall block or a tank none of whose points is within the kernel's reach
//    (2h) of the domain: it could act on nothing;
//  - a body with no point in the domain (its boxes as given, before
//    rotation_degrees turns them about their centre);
//  - a pressure probe outside the domain.
// What may be meant is a warning naming the place: a fluid block reaching
// past the domain of a scene with boundary conditions (a free boundary lets
// its points out), and walls, tanks and bodies reaching past a face. What is
// as designed but worth knowing is a note: a box whose side is not a whole
// number of spacings, whose points stop short of its face (by how much).
#pragma once

#include <string>
#include <vector>

#include "json/scene_source.hpp"

namespace swell {

// What the checks found that a run goes on with, "FILE:LINE:COL: /pointer:
// ..." each.
struct PlacementFindings {
    std::vector<std::string> warnings, notes;
};

// `scene` is resolved and consistent (no inverted box).
PlacementFindings check_placement(const SceneSource& source, const nlohmann::json& scene,
                                  int dimension);

}  // namespace swell
