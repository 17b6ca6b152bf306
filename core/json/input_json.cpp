#include "json/input_json.hpp"

#include <set>
#include <vector>

#include "json/json_locator.hpp"

namespace swell {

namespace {

// Thrown out of the parser's callback to stop at the first level too deep:
// nothing deeper is ever built.
struct TooDeep {};

// Where the bracket that opens level `level` is: its byte offset and the
// pointer of the value it opens, from one pass over the brackets, commas and
// keys outside strings (the callback that finds the level has neither). The
// text before it was accepted by the parser, so its tokens are valid.
struct Place {
    std::size_t offset = 0;
    std::string pointer;
};
Place place_of_level(const std::string& text, int level) {
    struct Open {
        bool object = false;
        std::string key;        // an object's current key
        std::size_t index = 0;  // an array's current item
    };
    std::vector<Open> open;
    bool in_string = false, expect_key = false, string_is_key = false;
    std::size_t string_start = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') {
                ++i;
            } else if (c == '"') {
                in_string = false;
                if (string_is_key) {
                    const std::string token = text.substr(string_start, i + 1 - string_start);
                    try {
                        open.back().key = nlohmann::json::parse(token).get<std::string>();
                    } catch (const nlohmann::json::exception&) {
                        open.back().key = token;
                    }
                }
            }
        } else if (c == '"') {
            in_string = true;
            string_is_key = expect_key;
            expect_key = false;
            string_start = i;
        } else if (c == '{' || c == '[') {
            if (static_cast<int>(open.size()) + 1 == level) {
                Place place{i, ""};
                for (const Open& o : open)
                    place.pointer +=
                        "/" + (o.object ? escape_pointer_token(o.key) : std::to_string(o.index));
                return place;
            }
            open.push_back({c == '{', "", 0});
            expect_key = c == '{';
        } else if (c == '}' || c == ']') {
            if (!open.empty())
                open.pop_back();
        } else if (c == ',' && !open.empty()) {
            if (open.back().object)
                expect_key = true;
            else
                ++open.back().index;
        }
    }
    return {text.size(), ""};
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
        const Place place = place_of_level(text, max_json_depth + 1);
        return JsonFault{JsonFault::Kind::too_deep, place.offset, "", place.pointer};
    } catch (const nlohmann::json::parse_error& e) {
        std::string what = e.what();
        // nlohmann's text is "[json.exception.parse_error.101] parse error at line 3, column 5:
        // syntax error while parsing object - ..."; keep the part after "syntax error".
        if (auto at = what.find("syntax error"); at != std::string::npos)
            what = what.substr(at);
        return JsonFault{JsonFault::Kind::syntax, e.byte > 0 ? e.byte - 1 : 0, what, ""};
    } catch (const nlohmann::json::exception& e) {
        // A number too large for a double ("1e999999") is out_of_range, not a
        // parse error, and carries no position (found by fuzzing).
        return JsonFault{JsonFault::Kind::syntax, std::nullopt, e.what(), ""};
    }
    if (duplicate)
        return JsonFault{JsonFault::Kind::duplicate_key, std::nullopt, *duplicate, ""};
    return std::nullopt;
}

}  // namespace swell
