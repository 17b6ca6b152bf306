#include "json/json_locator.hpp"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "json/input_json.hpp"

namespace swell {

std::string escape_pointer_token(const std::string& token) {
    std::string out;
    for (char c : token) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

SourcePosition JsonLocator::position_of(const std::string& text, std::size_t offset) {
    SourcePosition p{1, 1};
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++p.line;
            p.column = 1;
        } else {
            ++p.column;
        }
    }
    return p;
}

namespace {

class Scanner {
  public:
    Scanner(const std::string& text, std::map<std::string, SourcePosition>& values,
            std::map<std::string, SourcePosition>& keys, std::optional<DuplicateKey>& duplicate)
        : text_(text), values_(values), keys_(keys), duplicate_(duplicate) {}

    void run() { value("", 1); }

  private:
    void advance() {
        if (text_[i_] == '\n') {
            ++line_;
            column_ = 1;
        } else {
            ++column_;
        }
        ++i_;
    }
    void skip_space() {
        while (i_ < text_.size() &&
               (text_[i_] == ' ' || text_[i_] == '\t' || text_[i_] == '\n' || text_[i_] == '\r'))
            advance();
    }
    SourcePosition here() const { return {line_, column_}; }

    std::string string_token() {
        const std::size_t start = i_;
        advance();  // opening quote
        while (i_ < text_.size() && text_[i_] != '"') {
            if (text_[i_] == '\\')
                advance();
            advance();
        }
        advance();  // closing quote
        // Let nlohmann decode the escapes of the key exactly as it did when parsing.
        return nlohmann::json::parse(text_.substr(start, i_ - start)).get<std::string>();
    }

    // `level`: of the containers this value would open (the top one is 1).
    void value(const std::string& pointer, int level) {
        skip_space();
        values_.emplace(pointer, here());
        if (i_ >= text_.size())
            return;
        const char c = text_[i_];
        if ((c == '{' || c == '[') && level > max_json_depth)
            throw std::length_error("JSON nested deeper than " + std::to_string(max_json_depth) +
                                    " levels given to the locator");
        if (c == '{') {
            advance();
            skip_space();
            while (i_ < text_.size() && text_[i_] != '}') {
                SourcePosition key_position = here();
                std::string child = pointer + "/" + escape_pointer_token(string_token());
                if (!keys_.emplace(child, key_position).second && !duplicate_)
                    duplicate_ = DuplicateKey{child, keys_[child], key_position};
                skip_space();
                advance();  // ':'
                value(child, level + 1);
                skip_space();
                if (i_ < text_.size() && text_[i_] == ',')
                    advance();
                skip_space();
            }
            advance();
        } else if (c == '[') {
            advance();
            skip_space();
            for (std::size_t index = 0; i_ < text_.size() && text_[i_] != ']'; ++index) {
                value(pointer + "/" + std::to_string(index), level + 1);
                skip_space();
                if (i_ < text_.size() && text_[i_] == ',')
                    advance();
                skip_space();
            }
            advance();
        } else if (c == '"') {
            string_token();
        } else {
            while (i_ < text_.size() && text_[i_] != ',' && text_[i_] != '}' && text_[i_] != ']' &&
                   text_[i_] != ' ' && text_[i_] != '\n' && text_[i_] != '\r' && text_[i_] != '\t')
                advance();
        }
    }

    const std::string& text_;
    std::map<std::string, SourcePosition>& values_;
    std::map<std::string, SourcePosition>& keys_;
    std::optional<DuplicateKey>& duplicate_;
    std::size_t i_ = 0;
    int line_ = 1, column_ = 1;
};

}  // namespace

JsonLocator::JsonLocator(const std::string& text) {
    Scanner(text, values_, keys_, duplicate_).run();
}

std::optional<SourcePosition> JsonLocator::value(const std::string& pointer) const {
    std::string p = pointer;
    while (true) {
        if (auto it = values_.find(p); it != values_.end())
            return it->second;
        if (p.empty())
            return std::nullopt;
        const std::size_t slash = p.rfind('/');
        p = slash == std::string::npos ? std::string() : p.substr(0, slash);
    }
}

std::optional<SourcePosition> JsonLocator::key(const std::string& pointer) const {
    if (auto it = keys_.find(pointer); it != keys_.end())
        return it->second;
    return value(pointer);
}

}  // namespace swell
