// Where each value of a JSON text is: JSON pointer -> line and column.
//
// nlohmann::json keeps no source positions, so after it has accepted a text
// this small scanner walks the same text once and records, for every value and
// every object key, where it starts. Error messages use it to point at
// "scene.json:12:9". It also finds keys that occur twice in one object, with
// both places (nlohmann keeps the last value without a word).
#pragma once

#include <map>
#include <optional>
#include <string>

namespace swell {

struct SourcePosition {
    int line = 0;    // 1-based
    int column = 0;  // 1-based, in bytes
};

// A key given twice in one object: where each of the two is.
struct DuplicateKey {
    std::string pointer;  // the member's pointer, "/fluid/spacing"
    SourcePosition first, second;
};

class JsonLocator {
  public:
    JsonLocator() = default;
    // `text` must be valid JSON nested at most max_json_depth levels (read it
    // with read_input_json first); the scanner recurses once per level and
    // throws std::length_error past the bound rather than overflow the stack.
    explicit JsonLocator(const std::string& text);

    // Where the value at `pointer` starts; for a pointer that does not exist,
    // the position of its nearest existing ancestor.
    std::optional<SourcePosition> value(const std::string& pointer) const;
    // Where the key of the member at `pointer` starts (for "unknown key" errors).
    std::optional<SourcePosition> key(const std::string& pointer) const;
    // Whether the text has a value at exactly `pointer`.
    bool has(const std::string& pointer) const { return values_.count(pointer) > 0; }
    // The first key, in the text's order, that its object has twice.
    const std::optional<DuplicateKey>& first_duplicate_key() const { return duplicate_; }

    // Line and column of a byte offset (for nlohmann's syntax errors).
    static SourcePosition position_of(const std::string& text, std::size_t offset);

  private:
    std::map<std::string, SourcePosition> values_, keys_;
    std::optional<DuplicateKey> duplicate_;
};

// Escapes one reference token of a JSON pointer (RFC 6901: ~ -> ~0, / -> ~1).
std::string escape_pointer_token(const std::string& token);

}  // namespace swell
