#include "json/scene_source.hpp"

#include <nlohmann/json.hpp>

#include "json/input_json.hpp"

namespace swell {

namespace {
std::string place(const SourcePosition& p) {
    return std::to_string(p.line) + ":" + std::to_string(p.column);
}
}  // namespace

nlohmann::json parse_json_text(const std::string& file, const std::string& text) {
    nlohmann::json value;
    const std::optional<JsonFault> fault = read_input_json(text, value);
    if (!fault)
        return value;
    switch (fault->kind) {
        case JsonFault::Kind::syntax:
            if (!fault->offset)
                throw SceneError(file + ": not valid JSON: " + fault->detail);
            throw SceneError(file + ":" + place(JsonLocator::position_of(text, *fault->offset)) +
                             ": not valid JSON: " + fault->detail);
        case JsonFault::Kind::too_deep:
            // The pointer is 64 tokens long: its start says where, the rest is depth.
            throw SceneError(
                file + ":" + place(JsonLocator::position_of(text, *fault->offset)) + ": " +
                (fault->pointer.size() > 60 ? fault->pointer.substr(0, 57) + "..."
                                            : fault->pointer) +
                ": expected objects and arrays nested at most " + std::to_string(max_json_depth) +
                " levels deep, found level " + std::to_string(max_json_depth + 1) + " here");
        case JsonFault::Kind::duplicate_key:
            break;
    }
    // The text is valid JSON within the bound: the locator can find both places.
    const JsonLocator locator(text);
    const std::optional<DuplicateKey>& twice = locator.first_duplicate_key();
    if (!twice)  // cannot happen: the parser and the locator read keys alike
        throw SceneError(file + ": " + fault->describe());
    std::string message = file;
    message.append(":")
        .append(place(twice->second))
        .append(": ")
        .append(twice->pointer)
        .append(": expected each key once in an object, found ")
        .append(nlohmann::json(fault->detail).dump())
        .append(" again (first at ")
        .append(place(twice->first))
        .append(")");
    throw SceneError(message);
}

void SceneSource::fail(const std::string& pointer, const std::string& message, bool at_key) const {
    throw SceneError(describe(pointer, message, at_key));
}

std::string SceneSource::describe(const std::string& pointer, const std::string& message,
                                  bool at_key) const {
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
            return text;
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
    return text;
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
