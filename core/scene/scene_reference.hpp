// The scene language described from its declarations: a JSON Schema for
// editors (`swell schema`) and a Markdown reference (`swell docs`, which
// is docs/scene-language.md). Neither is written by hand, so neither drifts.
#pragma once

#include <string>

#include "plugin/plugin_registry.hpp"
#include "swell/parameters.hpp"

namespace swell {

// `registry` must have loaded the plugins to include (load_all()).
Json scene_json_schema(const PluginRegistry& registry);
std::string scene_reference_markdown(const PluginRegistry& registry);
// One plugin type's parameters as a plain-text table (`swell plugins TYPE`).
std::string describe_type(const TypeInfo& type, const std::string& library);

}  // namespace swell
