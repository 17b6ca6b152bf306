#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "plugin/closest_match.hpp"

using swell::closest_match;
using swell::join_names;

namespace {
const std::vector<std::string> kernels{"cubic_spline", "wendland_c2"};
}

TEST(ClosestMatch, OneLetterMissingSuggestsTheType) {
    EXPECT_EQ(closest_match("cubic_splin", kernels), std::optional<std::string>("cubic_spline"));
    EXPECT_EQ(closest_match("wendland_c", kernels), std::optional<std::string>("wendland_c2"));
}

TEST(ClosestMatch, SubstitutionAndTranspositionAreTypos) {
    EXPECT_EQ(closest_match("cubic-spline", kernels), std::optional<std::string>("cubic_spline"));
    // A swap of two letters is two substitutions, within the tolerance.
    EXPECT_EQ(closest_match("wnedland_c2", kernels), std::optional<std::string>("wendland_c2"));
}

TEST(ClosestMatch, PrefixSuggestsTheLongerName) {
    // "cubic" is 7 edits from "cubic_spline", far beyond the typo tolerance of a
    // five-letter word, yet a plausible intent.
    EXPECT_EQ(closest_match("cubic", kernels), std::optional<std::string>("cubic_spline"));
    EXPECT_EQ(closest_match("wend", kernels), std::optional<std::string>("wendland_c2"));
}

TEST(ClosestMatch, FarWordGetsNoSuggestion) {
    EXPECT_EQ(closest_match("gaussian", kernels), std::nullopt);
    EXPECT_EQ(closest_match("quintic", kernels), std::nullopt);
    EXPECT_EQ(closest_match("spline", kernels), std::nullopt);  // a suffix is not a prefix
}

TEST(ClosestMatch, ExactMatchIsNotASuggestion) {
    // The word is already valid: there is nothing to correct.
    EXPECT_EQ(closest_match("cubic_spline", kernels), std::nullopt);
}

TEST(ClosestMatch, NoCandidatesOrEmptyWordGetNoSuggestion) {
    EXPECT_EQ(closest_match("cubic_splin", {}), std::nullopt);
    // The empty word is a prefix of everything but must not suggest anything.
    EXPECT_EQ(closest_match("", kernels), std::nullopt);
}

TEST(ClosestMatch, PicksTheNearestOfSeveral) {
    const std::vector<std::string> eos{"tait", "linear", "tillotson"};
    EXPECT_EQ(closest_match("tiat", eos), std::optional<std::string>("tait"));
    EXPECT_EQ(closest_match("linaer", eos), std::optional<std::string>("linear"));
    EXPECT_EQ(closest_match("tilotson", eos), std::optional<std::string>("tillotson"));
}

TEST(ClosestMatch, ToleranceGrowsWithWordLength) {
    // Tolerance is max(2, length/3): 3 edits are too many for a 6-letter word ...
    EXPECT_EQ(closest_match("abcxyz", {"abcdef"}), std::nullopt);
    // ... but allowed for a 9-letter one.
    EXPECT_EQ(closest_match("abcdefxyz", {"abcdefghi"}), std::optional<std::string>("abcdefghi"));
    // And 2 edits are allowed even for a short word (4/3 rounds down to 1).
    EXPECT_EQ(closest_match("linr", {"linear"}), std::optional<std::string>("linear"));
}

TEST(JoinNames, CommaSeparated) {
    EXPECT_EQ(join_names({"a", "b", "c"}), "a, b, c");
    EXPECT_EQ(join_names({"cubic_spline"}), "cubic_spline");
    EXPECT_EQ(join_names({}), "(none)");
}
