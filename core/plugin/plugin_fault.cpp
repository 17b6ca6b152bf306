#include "plugin/plugin_fault.hpp"

#include <exception>

#include <nlohmann/json.hpp>

#include "json/scene_source.hpp"

namespace swell {

std::string PluginOrigin::describe(bool with_pointer) const {
    std::string text = category + " '" + type + "'";
    if (with_pointer && !pointer.empty())
        text += " (" + pointer + ")";
    text += " from " + (library.empty() ? std::string("an unknown library") : library.string());
    return text;
}

std::string current_exception_text() {
    // Rethrown to be told apart: the only way to look inside a caught `...`.
    try {
        throw;
    } catch (const std::exception& e) {
        return e.what();
    } catch (...) {
        return "an exception not derived from std::exception";
    }
}

std::string plugin_fault_message(const PluginOrigin& who, const CallSite& site,
                                 std::string_view verb, std::string_view detail,
                                 bool with_pointer) {
    std::string text = who.describe(with_pointer);
    text.append(" ").append(verb).append(" during '").append(site.phase).append("'");
    if (site.during_run())
        text.append(" at step ")
            .append(std::to_string(site.step))
            .append(", t = ")
            .append(nlohmann::json(site.time).dump())
            .append(" s");
    text.append(": ").append(detail);
    return text;
}

void throw_plugin_fault(const PluginOrigin& who, const CallSite& site, std::string_view verb,
                        std::string_view detail) {
    if (site.during_run())
        throw RunError(plugin_fault_message(who, site, verb, detail));
    if (site.scene)  // "FILE:LINE:COL: /pointer: " comes first, so the message leaves it out
        site.scene->fail(who.pointer, plugin_fault_message(who, site, verb, detail, false));
    throw InputError(plugin_fault_message(who, site, verb, detail));
}

}  // namespace swell
