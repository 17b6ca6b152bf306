// From a scene file and command-line overrides to a validated, resolved scene.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "json/scene_source.hpp"
#include "plugin/plugin_registry.hpp"

namespace swell {

// One `--set /json/pointer=value`. The value is read as JSON when it parses as
// JSON, and as a string otherwise (so --set /name=tank needs no quotes).
struct SetOverride {
    std::string pointer;
    Json value;
};
SetOverride parse_set_override(const std::string& argument);

struct LoadedScene {
    SceneSource source;
    Json resolved;  // every default filled in; what the run folder records
    int dimension = 3;
    std::filesystem::path directory;  // the scene file's folder
    std::unique_ptr<PluginRegistry> registry;
    // What the loader found odd but possibly meant ("FILE:LINE:COL: /pointer:
    // ..."): a run logs them, `swell validate` prints them.
    std::vector<std::string> warnings;
    // What is as designed but worth knowing (a box whose points stop short of
    // its face): a run logs them as info, `swell validate` prints them.
    std::vector<std::string> notes;
};

// Throws InputError (SceneError where a place in the scene is known).
LoadedScene load_scene(const std::string& file, const std::vector<SetOverride>& overrides = {});

// As load_scene, from text already in memory (tests, fuzzing). `file` names it in messages.
LoadedScene load_scene_text(const std::string& file, const std::string& text,
                            const std::vector<SetOverride>& overrides = {});

}  // namespace swell
