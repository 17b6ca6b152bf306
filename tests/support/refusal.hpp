// What a scene's loading and set-up refuse it with, for tests of refusals.
#pragma once

#include <string>
#include <vector>

#include "errors.hpp"
#include "simulation/simulation.hpp"
#include "support/scene_files.hpp"

namespace swell_test {

// The InputError's text, or "" when the scene loads and sets up.
inline std::string refusal_of(const std::string& file, const std::vector<std::string>& sets) {
    try {
        swell::LoadedScene scene = load(file, sets);
        swell::Simulation simulation(scene);
    } catch (const swell::InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace swell_test
