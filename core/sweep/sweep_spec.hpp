// A sweep file: one base scene run several times, each member with its own
// --set-style overrides. Either a list of members or a grid (every
// combination of each pointer's values):
//
//   {"scene": "../scenes/surfing/surfing_quick.json",   relative to this file
//    "set": {"/time/end": 0.5},                          optional, every member
//    "members": [{"name": "soft", "set": {"/bodies/0/controller/mu": 0.5}},
//                {"set": {"/bodies/0/controller/mu": 2}}]}        name: member_001
//
//   {"scene": "...", "grid": {"/fluid/eos/c": [20, 40], "/time/step": [1e-4, 2e-4]}}
//
// "from" (optional, relative to this file) names a checkpoint every member
// starts from, as `swell run --from` does: one relaxed state, many runs.
//
// A grid's members are member_000, member_001, ...: the pointers in
// alphabetical order, the last varying fastest. Errors name the file, line,
// column and JSON pointer, what was expected and what was found.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene_loader.hpp"

namespace swell {

struct SweepMember {
    std::string name;                    // its folder's name in the sweep folder
    std::vector<SetOverride> overrides;  // the sweep's "set", then the member's own
    std::string pointer;                 // where it was declared: "/members/2", "/grid"
    std::string place;                   // "FILE:LINE:COL: /members/2", for messages
};

struct SweepSpec {
    std::filesystem::path file;   // the sweep file, as given
    std::filesystem::path scene;  // the base scene, resolved against the sweep file's folder
    std::filesystem::path from;   // the checkpoint members start from; empty: the scene's start
    std::vector<SweepMember> members;
};

// Throws SceneError (InputError) with FILE:LINE:COL: /pointer: message.
SweepSpec load_sweep(const std::string& file);
SweepSpec parse_sweep(const std::string& file, const std::string& text);

}  // namespace swell
