#include "plugin/closest_match.hpp"

#include <algorithm>

namespace swell {

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        previous[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
        }
        std::swap(previous, current);
    }
    return previous[b.size()];
}
}  // namespace

std::optional<std::string> closest_match(const std::string& word,
                                         const std::vector<std::string>& candidates) {
    std::optional<std::string> best;
    std::size_t best_distance = 0;
    for (const auto& candidate : candidates) {
        std::size_t d = edit_distance(word, candidate);
        // A prefix ("cubic" for "cubic_spline") is a plausible intent too.
        if (candidate.rfind(word, 0) == 0 && !word.empty())
            d = std::min<std::size_t>(d, 1);
        if (!best || d < best_distance) {
            best = candidate;
            best_distance = d;
        }
    }
    const std::size_t tolerance = std::max<std::size_t>(2, word.size() / 3);
    if (best && best_distance <= tolerance && best_distance > 0)
        return best;
    return std::nullopt;
}

std::string join_names(const std::vector<std::string>& names) {
    if (names.empty())
        return "(none)";
    std::string text;
    for (const auto& n : names)
        text += (text.empty() ? "" : ", ") + n;
    return text;
}

}  // namespace swell
