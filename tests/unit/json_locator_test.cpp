#include <gtest/gtest.h>

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "json/json_locator.hpp"

using swell::JsonLocator;
using swell::SourcePosition;

namespace {

// Column numbers below are 1-based byte columns, counted by hand on this text.
const std::string scene_text = R"({
  "name": "tank",
  "fluid": {
    "kernel": {"type": "cubic_spline"},
    "blocks": [
      {"min": [0, 0.5], "max": [1, 2]},
      [true, null, -1.5e3]
    ]
  },
  "a/b~c": {"x": 1},
  "say": "he said \"hi\"", "after": 42
}
)";

::testing::AssertionResult at(const std::optional<SourcePosition>& p, int line, int column) {
    if (!p)
        return ::testing::AssertionFailure() << "no position";
    if (p->line != line || p->column != column)
        return ::testing::AssertionFailure()
               << "at " << p->line << ":" << p->column << ", expected " << line << ":" << column;
    return ::testing::AssertionSuccess();
}

class JsonLocatorTest : public ::testing::Test {
  protected:
    void SetUp() override {
        // The locator's contract: the text is valid JSON. Check the fixture keeps it.
        ASSERT_TRUE(nlohmann::json::accept(scene_text));
    }
    JsonLocator locator{scene_text};
};

}  // namespace

TEST_F(JsonLocatorTest, RootValueStartsAtTheFirstByte) {
    EXPECT_TRUE(at(locator.value(""), 1, 1));
}

TEST_F(JsonLocatorTest, TopLevelValuesAndKeys) {
    EXPECT_TRUE(at(locator.key("/name"), 2, 3));
    EXPECT_TRUE(at(locator.value("/name"), 2, 11));
    EXPECT_TRUE(at(locator.key("/fluid"), 3, 3));
    EXPECT_TRUE(at(locator.value("/fluid"), 3, 12));
}

TEST_F(JsonLocatorTest, NestedObjects) {
    EXPECT_TRUE(at(locator.key("/fluid/kernel"), 4, 5));
    EXPECT_TRUE(at(locator.value("/fluid/kernel"), 4, 15));
    EXPECT_TRUE(at(locator.key("/fluid/kernel/type"), 4, 16));
    EXPECT_TRUE(at(locator.value("/fluid/kernel/type"), 4, 24));
}

TEST_F(JsonLocatorTest, ArraysAreIndexedFromZero) {
    EXPECT_TRUE(at(locator.key("/fluid/blocks"), 5, 5));
    EXPECT_TRUE(at(locator.value("/fluid/blocks"), 5, 15));
    EXPECT_TRUE(at(locator.value("/fluid/blocks/0"), 6, 7));
    EXPECT_TRUE(at(locator.key("/fluid/blocks/0/min"), 6, 8));
    EXPECT_TRUE(at(locator.value("/fluid/blocks/0/min"), 6, 15));
    EXPECT_TRUE(at(locator.value("/fluid/blocks/0/min/0"), 6, 16));
    EXPECT_TRUE(at(locator.value("/fluid/blocks/0/min/1"), 6, 19));
    EXPECT_TRUE(at(locator.key("/fluid/blocks/0/max"), 6, 25));
    EXPECT_TRUE(at(locator.value("/fluid/blocks/0/max"), 6, 32));
    EXPECT_TRUE(at(locator.value("/fluid/blocks/0/max/0"), 6, 33));
    EXPECT_TRUE(at(locator.value("/fluid/blocks/0/max/1"), 6, 36));
}

TEST_F(JsonLocatorTest, ArrayOfLiteralsInsideAnArray) {
    EXPECT_TRUE(at(locator.value("/fluid/blocks/1"), 7, 7));
    EXPECT_TRUE(at(locator.value("/fluid/blocks/1/0"), 7, 8));   // true
    EXPECT_TRUE(at(locator.value("/fluid/blocks/1/1"), 7, 14));  // null
    EXPECT_TRUE(at(locator.value("/fluid/blocks/1/2"), 7, 20));  // -1.5e3
}

TEST_F(JsonLocatorTest, KeyWithSlashAndTildeIsEscapedInThePointer) {
    // RFC 6901: "/" -> "~1", "~" -> "~0"; the key is "a/b~c".
    EXPECT_TRUE(at(locator.key("/a~1b~0c"), 10, 3));
    EXPECT_TRUE(at(locator.value("/a~1b~0c"), 10, 12));
    EXPECT_TRUE(at(locator.key("/a~1b~0c/x"), 10, 13));
    EXPECT_TRUE(at(locator.value("/a~1b~0c/x"), 10, 18));
}

TEST_F(JsonLocatorTest, StringWithAnEscapedQuoteDoesNotEndEarly) {
    EXPECT_TRUE(at(locator.value("/say"), 11, 10));
    // "he said \"hi\"" spans columns 10..25; had the scanner stopped at the first
    // escaped quote, the next key would be misplaced or lost.
    EXPECT_TRUE(at(locator.key("/after"), 11, 28));
    EXPECT_TRUE(at(locator.value("/after"), 11, 37));
}

TEST_F(JsonLocatorTest, MissingPointerFallsBackToNearestAncestor) {
    EXPECT_TRUE(at(locator.value("/fluid/kernel/missing"), 4, 15));  // -> /fluid/kernel
    EXPECT_TRUE(at(locator.value("/fluid/blocks/7/min"), 5, 15));    // -> /fluid/blocks
    EXPECT_TRUE(at(locator.value("/fluid/blocks/0/min/5"), 6, 15));  // -> .../min
    EXPECT_TRUE(at(locator.value("/nothing/here"), 1, 1));           // -> the root
    // Unescaped "/" in a pointer is a separator, so "/a/b~c" is not the key "a/b~c".
    EXPECT_TRUE(at(locator.value("/a/b~0c"), 1, 1));
}

TEST_F(JsonLocatorTest, MissingKeyFallsBackToTheValueOfItsAncestor) {
    EXPECT_TRUE(at(locator.key("/fluid/eos"), 3, 12));  // value of /fluid, not its key
}

TEST(JsonLocator, DefaultConstructedKnowsNothing) {
    JsonLocator empty;
    EXPECT_FALSE(empty.value("").has_value());
    EXPECT_FALSE(empty.value("/a/b").has_value());
    EXPECT_FALSE(empty.key("/a").has_value());
}

TEST(JsonLocator, CarriageReturnLineFeedCountsAsOneLine) {
    const std::string text = "{\r\n  \"a\": [1,\r\n\t2]\r\n}";
    JsonLocator locator(text);
    EXPECT_TRUE(at(locator.key("/a"), 2, 3));
    EXPECT_TRUE(at(locator.value("/a"), 2, 8));
    EXPECT_TRUE(at(locator.value("/a/0"), 2, 9));
    EXPECT_TRUE(at(locator.value("/a/1"), 3, 2));  // a tab is one byte
}

TEST(JsonLocator, UnicodeEscapesInKeysAreDecoded) {
    // The key "\u00e9" is the two-byte UTF-8 "é"; the pointer uses the decoded key.
    const std::string text = R"({"\u00e9": 1, "b": "\\"})";
    JsonLocator locator(text);
    EXPECT_TRUE(at(locator.key("/\xc3\xa9"), 1, 2));
    EXPECT_TRUE(at(locator.value("/\xc3\xa9"), 1, 12));
    // A string ending in an escaped backslash ends at the following quote.
    EXPECT_TRUE(at(locator.key("/b"), 1, 15));
    EXPECT_TRUE(at(locator.value("/b"), 1, 20));
}

TEST(JsonLocator, EmptyContainers) {
    JsonLocator locator(R"({"o": {}, "a": [], "n": 0})");
    EXPECT_TRUE(at(locator.value("/o"), 1, 7));
    EXPECT_TRUE(at(locator.value("/a"), 1, 16));
    EXPECT_TRUE(at(locator.value("/n"), 1, 25));
    EXPECT_TRUE(at(locator.value("/a/0"), 1, 16));  // no element: falls back to the array
}

TEST(JsonLocator, PositionOfByteOffset) {
    const std::string text = "ab\ncd\n\nx";  // a0 b1 \n2 c3 d4 \n5 \n6 x7
    EXPECT_TRUE(at(JsonLocator::position_of(text, 0), 1, 1));
    EXPECT_TRUE(at(JsonLocator::position_of(text, 1), 1, 2));
    EXPECT_TRUE(at(JsonLocator::position_of(text, 2), 1, 3));  // the newline itself ends line 1
    EXPECT_TRUE(at(JsonLocator::position_of(text, 3), 2, 1));
    EXPECT_TRUE(at(JsonLocator::position_of(text, 4), 2, 2));
    EXPECT_TRUE(at(JsonLocator::position_of(text, 6), 3, 1));
    EXPECT_TRUE(at(JsonLocator::position_of(text, 7), 4, 1));
    // Offsets past the end stop at the end of the text.
    EXPECT_TRUE(at(JsonLocator::position_of(text, 8), 4, 2));
    EXPECT_TRUE(at(JsonLocator::position_of(text, 1000), 4, 2));
    EXPECT_TRUE(at(JsonLocator::position_of("", 5), 1, 1));
}

TEST(JsonLocator, PositionOfAgreesWithTheScanner) {
    // The position of a value's first byte, computed from its offset, is where the
    // scanner says it starts.
    const std::size_t offset = scene_text.find("-1.5e3");
    ASSERT_NE(offset, std::string::npos);
    const SourcePosition p = JsonLocator::position_of(scene_text, offset);
    EXPECT_TRUE(at(JsonLocator(scene_text).value("/fluid/blocks/1/2"), p.line, p.column));
}

TEST(JsonLocator, EscapePointerToken) {
    EXPECT_EQ(swell::escape_pointer_token("plain"), "plain");
    EXPECT_EQ(swell::escape_pointer_token("a/b~c"), "a~1b~0c");
    // "~" is escaped first in effect: a literal "~1" must not read back as "/".
    EXPECT_EQ(swell::escape_pointer_token("~1"), "~01");
    EXPECT_EQ(swell::escape_pointer_token("//"), "~1~1");
    EXPECT_EQ(swell::escape_pointer_token(""), "");
}

TEST(JsonLocator, PointerWithoutLeadingSlashFallsBackToTheRoot) {
    // A pointer without a leading "/" (malformed, from a plugin say) must not
    // hang the ancestor walk: it falls back to the root.
    JsonLocator locator(scene_text);
    EXPECT_TRUE(at(locator.value("fluid"), 1, 1));
}
