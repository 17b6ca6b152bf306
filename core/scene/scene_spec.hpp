// The scene language's core sections, declared with the same ParameterSpec
// builders plugins use. Validation, defaults, `swell schema` and
// docs/scene-language.md all come from this one declaration.
#pragma once

#include <vector>

#include "swell/parameters.hpp"

namespace swell {

// The members of the scene's top-level object.
const std::vector<ParameterSpec>& scene_members();

// The version of the scene language this core reads ("format" in a scene).
constexpr int scene_format_version = 1;

}  // namespace swell
