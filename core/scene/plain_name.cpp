#include "scene/plain_name.hpp"

namespace swell {

namespace {
bool plain(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
}
}  // namespace

bool is_plain_name(const std::string& name) {
    if (name.empty())
        return false;
    for (const char c : name)
        if (!plain(c))
            return false;
    return true;
}

std::string plain_name_from(const std::string& text, const std::string& fallback) {
    if (text.empty())
        return fallback;
    std::string name = text;
    for (char& c : name)
        if (!plain(c))
            c = '_';
    return name;
}

}  // namespace swell
