#include "scene/scene_source.hpp"

#include <nlohmann/json.hpp>

namespace swell {

nlohmann::json parse_json_text(const std::string& file, const std::string& text) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        const SourcePosition p = JsonLocator::position_of(text, e.byte > 0 ? e.byte - 1 : 0);
        std::string what = e.what();
        // nlohmann's text is "[json.exception.parse_error.101] parse error at line 3, column 5:
        // syntax error while parsing object - ..."; keep the part after "syntax error".
        if (auto at = what.find("syntax error"); at != std::string::npos)
            what = what.substr(at);
        throw SceneError(file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) +
                         ": not valid JSON: " + what);
    } catch (const nlohmann::json::exception& e) {
        // A number too large for a double ("1e999999") is out_of_range, not a
        // parse error, and carries no position (found by fuzzing).
        throw SceneError(file + ": not valid JSON: " + e.what());
    }
}

void SceneSource::fail(const std::string& pointer, const std::string& message, bool at_key) const {
    // Built with append rather than operator+ chains: GCC 12 at -O3 warns
    // falsely (-Wrestrict, GCC bug 105329) on long chains of string +.
    std::string text;
    const std::string shown = pointer.empty() ? std::string("/") : pointer;
    for (const auto& set : set_pointers) {
        // The value came from --set, or --set made the section it sits in.
        const bool made_by_set = set.rfind(pointer + "/", 0) == 0 && !locator.has(pointer);
        if (pointer == set || pointer.rfind(set + "/", 0) == 0 || made_by_set) {
            text.append("--set ").append(set).append(": ").append(shown).append(": ").append(
                message);
            text.append(" (scene ").append(file).append(")");
            throw SceneError(text);
        }
    }
    auto position = at_key ? locator.key(pointer) : locator.value(pointer);
    text = file;
    if (position)
        text.append(":")
            .append(std::to_string(position->line))
            .append(":")
            .append(std::to_string(position->column));
    text.append(": ").append(shown).append(": ").append(message);
    throw SceneError(text);
}

std::string describe_found(const nlohmann::json& value) {
    std::string text = value.dump();
    if (text.size() > 40)
        text = text.substr(0, 37) + "...";
    switch (value.type()) {
        case nlohmann::json::value_t::object:
            return "an object " + text;
        case nlohmann::json::value_t::array:
            return "an array " + text;
        case nlohmann::json::value_t::string:
            return "the string " + text;
        case nlohmann::json::value_t::boolean:
            return "the boolean " + text;
        case nlohmann::json::value_t::null:
            return "null";
        default:
            return text;
    }
}

}  // namespace swell
