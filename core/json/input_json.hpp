// JSON read from files and arguments a user gives (scenes, sweeps, --set
// values, run folders' summaries and scenes, checkpoint headers, plugin
// manifests): parsed with a bound on nesting, and with duplicate keys found.
//
// nlohmann::json parses without recursion, but much of what handles a value
// afterwards recurses once per level (dump(), comparison, the locator's
// scanner), so 100,000 levels of {"a": ...} overflowed the stack. A scene
// needs a few levels; bounding every input at max_json_depth bounds every
// later recursion too. Duplicate keys are legal JSON that nlohmann resolves
// by keeping the last value, silently: a scene with "spacing" twice means
// one of them by mistake, so readers refuse them.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace swell {

// Levels of objects and arrays a JSON input may have (the top-level value is
// level 1). Scenes use about 5; checkpoint headers, which hold a resolved
// scene, about 8.
inline constexpr int max_json_depth = 64;

// What is wrong with a JSON text.
struct JsonFault {
    enum class Kind {
        syntax,         // not JSON (or a number too large for a double)
        too_deep,       // nested deeper than max_json_depth
        duplicate_key,  // an object has a key twice (the text is otherwise valid)
    };
    Kind kind = Kind::syntax;
    // The byte where it was found: the syntax error, the first bracket past
    // the bound. None for a number out of range and for duplicate keys (the
    // locator finds both places of those).
    std::optional<std::size_t> offset;
    std::string detail;   // the parser's words for a syntax error; the key for duplicate_key
    std::string pointer;  // too_deep: the pointer of the value that opens the level past the bound

    // "syntax error while parsing ...", "nested deeper than 64 levels", "the key 'a' twice in one
    // object".
    std::string describe() const;
};

// Parses `text` into `value`; returns what is wrong instead when something is
// (`value` is then unspecified). Throws nothing, recurses on nothing.
std::optional<JsonFault> read_input_json(const std::string& text, nlohmann::json& value);

}  // namespace swell
