// A scene's text as read, with what is needed to say where an error is.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "json/json_locator.hpp"

namespace swell {

// An error in a scene: one line, "FILE:LINE:COL: /pointer: what was expected, what was found".
class SceneError : public InputError {
  public:
    using InputError::InputError;
};

struct SceneSource {
    std::string file;                       // as given on the command line
    std::string text;                       // the file's contents
    JsonLocator locator;                    // positions in text
    std::vector<std::string> set_pointers;  // values that came from --set

    // Throws SceneError for the value (or, with at_key, the key) at `pointer`.
    [[noreturn]] void fail(const std::string& pointer, const std::string& message,
                           bool at_key = false) const;
    // The same message without throwing it ("FILE:LINE:COL: /pointer: message"): for warnings.
    std::string describe(const std::string& pointer, const std::string& message,
                         bool at_key = false) const;
};

// Parses a JSON file's text (scenes and sweep files alike) with
// read_input_json; throws SceneError "FILE:LINE:COL: not valid JSON: ..." at
// a syntax error, at the level past max_json_depth, and for a key given twice
// in one object ("FILE:LINE:COL: /pointer: expected each key once in an
// object, found "key" again (first at LINE:COL)").
nlohmann::json parse_json_text(const std::string& file, const std::string& text);

// A short description of a JSON value for "found ..." in messages.
std::string describe_found(const nlohmann::json& value);

}  // namespace swell
