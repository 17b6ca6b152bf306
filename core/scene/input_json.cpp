#include "scene/input_json.hpp"

#include <set>
#include <vector>

namespace swell {

namespace {

// Thrown out of the parser's callback to stop at the first level too deep:
// nothing deeper is ever built.
struct TooDeep {};

// The byte offset of the bracket that opens level `level`, scanning brackets
// outside strings (the callback that finds the level has no position).
std::size_t offset_of_level(const std::string& text, int level) {
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '{' || c == '[') {
            if (++depth == level)
                return i;
        } else if (c == '}' || c == ']') {
            --depth;
        }
    }
    return text.size();
}

}  // namespace

std::string JsonFault::describe() const {
    switch (kind) {
        case Kind::too_deep:
            return "nested deeper than " + std::to_string(max_json_depth) +
                   " levels of objects and arrays";
        case Kind::duplicate_key:
            return "the key " + nlohmann::json(detail).dump() + " twice in one object";
        case Kind::syntax:
            break;
    }
    return detail;
}

std::optional<JsonFault> read_input_json(const std::string& text, nlohmann::json& value) {
    // The keys seen in each open container (arrays keep an empty set), so
    // that a key is compared only with its siblings.
    std::vector<std::set<std::string>> keys;
    std::optional<std::string> duplicate;
    const nlohmann::json::parser_callback_t track =
        [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
            using Event = nlohmann::json::parse_event_t;
            switch (event) {
                case Event::object_start:
                case Event::array_start:
                    // `depth` counts the containers around this one.
                    if (depth >= max_json_depth)
                        throw TooDeep{};
                    keys.emplace_back();
                    break;
                case Event::object_end:
                case Event::array_end:
                    keys.pop_back();
                    break;
                case Event::key:
                    // The first duplicate is reported once the whole text has
                    // parsed: a syntax error later in the text comes first.
                    if (!keys.back().insert(parsed.get<std::string>()).second && !duplicate)
                        duplicate = parsed.get<std::string>();
                    break;
                case Event::value:
                    break;
            }
            return true;
        };
    try {
        value = nlohmann::json::parse(text, track);
    } catch (const TooDeep&) {
        return JsonFault{JsonFault::Kind::too_deep, offset_of_level(text, max_json_depth + 1), ""};
    } catch (const nlohmann::json::parse_error& e) {
        std::string what = e.what();
        // nlohmann's text is "[json.exception.parse_error.101] parse error at line 3, column 5:
        // syntax error while parsing object - ..."; keep the part after "syntax error".
        if (auto at = what.find("syntax error"); at != std::string::npos)
            what = what.substr(at);
        return JsonFault{JsonFault::Kind::syntax, e.byte > 0 ? e.byte - 1 : 0, what};
    } catch (const nlohmann::json::exception& e) {
        // A number too large for a double ("1e999999") is out_of_range, not a
        // parse error, and carries no position (found by fuzzing).
        return JsonFault{JsonFault::Kind::syntax, std::nullopt, e.what()};
    }
    if (duplicate)
        return JsonFault{JsonFault::Kind::duplicate_key, std::nullopt, *duplicate};
    return std::nullopt;
}

}  // namespace swell
