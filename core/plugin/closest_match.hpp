#pragma once

#include <optional>
#include <string>
#include <vector>

namespace swell {

// The candidate nearest to `word` in edit distance, if it is near enough to be
// a plausible typo ("did you mean ...?"), else nothing.
std::optional<std::string> closest_match(const std::string& word,
                                         const std::vector<std::string>& candidates);

// "a, b, c" (or "(none)")
std::string join_names(const std::vector<std::string>& names);

}  // namespace swell
