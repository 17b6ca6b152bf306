// Checks a scene against its declaration and fills in every default.
#pragma once

#include <vector>

#include "json/scene_source.hpp"
#include "plugin/plugin_registry.hpp"
#include "swell/parameters.hpp"

namespace swell {

class SceneValidator {
  public:
    SceneValidator(const SceneSource& source, PluginRegistry& registry, int dimension)
        : source_(source), registry_(registry), dimension_(dimension) {}

    // The object at `pointer` validated against `members`, defaults filled in.
    // Throws SceneError at the first problem.
    Json object(const Json& value, const std::vector<ParameterSpec>& members,
                const std::string& pointer, const std::string& what = "");
    Json value(const Json& value, const ParameterSpec& spec, const std::string& pointer);

  private:
    Json plugin(const Json& value, const ParameterSpec& spec, const std::string& pointer);
    void check_range(const Json& found, const ParameterSpec& spec, const std::string& pointer);
    [[noreturn]] void expected(const ParameterSpec& spec, const Json& found,
                               const std::string& pointer);

    const SceneSource& source_;
    PluginRegistry& registry_;
    int dimension_;
};

}  // namespace swell
