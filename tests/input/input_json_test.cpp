// JSON input: nesting bounded at max_json_depth in every reader (100,000
// levels once overflowed the stack), duplicate keys refused with both places.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "errors.hpp"
#include "json/input_json.hpp"
#include "json/json_locator.hpp"
#include "scene/scene_loader.hpp"
#include "simulation/checkpoint_file.hpp"
#include "sweep/sweep_spec.hpp"

namespace {

std::string objects(int levels) {
    std::string text;
    for (int k = 0; k < levels; ++k)
        text += "{\"a\":";
    text += "1";
    text.append(static_cast<std::size_t>(levels), '}');
    return text;
}

std::string arrays(int levels) {
    return std::string(static_cast<std::size_t>(levels), '[') +
           std::string(static_cast<std::size_t>(levels), ']');
}

template <class Call>
std::string refusal(Call&& call) {
    try {
        call();
    } catch (const swell::InputError& e) {
        return e.what();
    }
    return "";
}

// A small valid 2D scene; `extra` goes in before the closing brace.
std::string scene(const std::string& extra = "") {
    return R"({"dimension": 2, "plugin_paths": [")" SWELL_TEST_PLUGIN_DIR R"("],
  "domain": {"min": [0, 0], "max": [0.4, 0.4]},
  "fluid": {"spacing": 0.02, "eos": {"type": "tait", "c": 20},
            "blocks": [{"min": [0.04, 0.04], "max": [0.2, 0.2]}]},
  "time": {"step": 0.0002, "end": 0.01})" +
           extra + "}";
}

}  // namespace

TEST(InputJson, SixtyFourLevelsAreReadAndSixtyFiveAreNot) {
    nlohmann::json value;
    EXPECT_FALSE(swell::read_input_json(objects(swell::max_json_depth), value));
    EXPECT_FALSE(swell::read_input_json(arrays(swell::max_json_depth), value));
    const auto fault = swell::read_input_json(objects(swell::max_json_depth + 1), value);
    ASSERT_TRUE(fault);
    EXPECT_EQ(fault->kind, swell::JsonFault::Kind::too_deep);
    // The offset is the bracket that opens level 65: after 64 times {"a":.
    EXPECT_EQ(fault->offset, 64u * 5u);
    const auto mixed = swell::read_input_json("[" + objects(swell::max_json_depth) + "]", value);
    ASSERT_TRUE(mixed);
    EXPECT_EQ(mixed->kind, swell::JsonFault::Kind::too_deep);
}

TEST(InputJson, TheLevelPastTheBoundIsNamedByItsPointer) {
    nlohmann::json value;
    const std::string text = R"({"x": [1, {"y/z\"": [2, "[{", )" + arrays(70) + "]}]}";
    const auto fault = swell::read_input_json(text, value);
    ASSERT_TRUE(fault);
    EXPECT_EQ(fault->kind, swell::JsonFault::Kind::too_deep);
    std::string expected = "/x/1/y~1z\"/2";
    for (int k = 4; k < swell::max_json_depth; ++k)
        expected += "/0";
    EXPECT_EQ(fault->pointer, expected);
    EXPECT_EQ(text.substr(*fault->offset, 3), "[[[");
}

TEST(InputJson, BracketsInsideStringsAreNotLevels) {
    nlohmann::json value;
    const std::string text = "{\"a\": \"" + std::string(200, '[') + "\\\"{{{\"}";
    EXPECT_FALSE(swell::read_input_json(text, value));
    EXPECT_EQ(value["a"].get<std::string>().size(), 204u);
}

TEST(InputJson, AHundredThousandLevelsAreRefusedEverywhere) {
    const std::string deep = objects(100000), deep_arrays = arrays(100000);
    nlohmann::json value;
    EXPECT_EQ(swell::read_input_json(deep, value)->kind, swell::JsonFault::Kind::too_deep);
    EXPECT_EQ(swell::read_input_json(deep_arrays, value)->kind, swell::JsonFault::Kind::too_deep);
    EXPECT_EQ(refusal([&] { swell::load_scene_text("deep.json", deep); }),
              "deep.json:1:321: /a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/...: "
              "expected objects and arrays nested at most 64 levels deep, found level 65 here");
    // A scene whose one value is deep, on the second line.
    EXPECT_NE(
        refusal([&] { swell::load_scene_text("s.json", scene(",\n\"x\": " + deep_arrays)); })
            .find("s.json:6:69: /x/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/...: "
                  "expected objects and arrays nested at most 64 levels deep"),
        std::string::npos);
    EXPECT_NE(refusal([&] { swell::parse_sweep("sweep.json", deep); })
                  .find("sweep.json:1:321: /a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/"
                        "a/a/...: expected objects and arrays nested"),
              std::string::npos);
    EXPECT_NE(refusal([&] { swell::parse_set_override("/description=" + deep_arrays); })
                  .find("bad --set /description: expected a value without nesting deeper than 64 "
                        "levels"),
              std::string::npos);
}

TEST(InputJson, ASetPointerDeeperThanTheBoundIsRefused) {
    std::string pointer;
    for (int k = 0; k < 100000; ++k)
        pointer += "/a";
    EXPECT_NE(refusal([&] {
                  swell::load_scene_text("s.json", scene(),
                                         {swell::parse_set_override(pointer + "=1")});
              }).find("expected a pointer of at most 64 levels, found 100000"),
              std::string::npos);
}

TEST(InputJson, ADeepCheckpointHeaderIsRefusedAsCorrupt) {
    // A well-formed file around a header nested 100,000 levels deep.
    const std::string header = objects(100000);
    std::string bytes = "SWELLCKP";
    const std::uint32_t version = swell::checkpoint_format_version;
    const std::uint64_t size = header.size();
    bytes.append(reinterpret_cast<const char*>(&version), 4);
    bytes.append(reinterpret_cast<const char*>(&size), 8);
    bytes += header;
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ULL;
    }
    bytes.append(reinterpret_cast<const char*>(&h), 8);
    EXPECT_EQ(refusal([&] { swell::parse_checkpoint(bytes, "deep.checkpoint"); }),
              "checkpoint deep.checkpoint: corrupt header (nested deeper than 64 levels of "
              "objects and arrays)");
}

TEST(InputJson, ADuplicateKeyIsRefusedWithBothPlaces) {
    const std::string text = "{\n  \"fluid\": {\"spacing\": 0.02,\n    \"spacing\": 0.01}\n}";
    nlohmann::json value;
    const auto fault = swell::read_input_json(text, value);
    ASSERT_TRUE(fault);
    EXPECT_EQ(fault->kind, swell::JsonFault::Kind::duplicate_key);
    EXPECT_EQ(fault->detail, "spacing");
    const swell::JsonLocator locator(text);
    ASSERT_TRUE(locator.first_duplicate_key());
    EXPECT_EQ(locator.first_duplicate_key()->pointer, "/fluid/spacing");
    EXPECT_EQ(refusal([&] { swell::load_scene_text("s.json", text); }),
              "s.json:3:5: /fluid/spacing: expected each key once in an object, found \"spacing\" "
              "again (first at 2:13)");
}

TEST(InputJson, DuplicatesAreSiblingsOnlyAndComparedDecoded) {
    nlohmann::json value;
    // The same key in two objects, or in an object and its child, is no duplicate.
    EXPECT_FALSE(swell::read_input_json(R"([{"a": 1}, {"a": 2}, {"a": {"a": 3}}])", value));
    // "\u0061" is "a": the same key spelled otherwise.
    const std::string text = R"({"blocks": [{}, {"min": [0, 0], "\u006din": [1, 1]}]})";
    const auto fault = swell::read_input_json(text, value);
    ASSERT_TRUE(fault);
    EXPECT_EQ(fault->kind, swell::JsonFault::Kind::duplicate_key);
    EXPECT_EQ(swell::JsonLocator(text).first_duplicate_key()->pointer, "/blocks/1/min");
    EXPECT_NE(refusal([&] { swell::load_scene_text("s.json", text); })
                  .find("s.json:1:33: /blocks/1/min: expected each key once in an object, found "
                        "\"min\" again (first at 1:18)"),
              std::string::npos);
}

TEST(InputJson, ASyntaxErrorBeforeADuplicateIsReportedFirst) {
    nlohmann::json value;
    const auto fault = swell::read_input_json(R"({"a": 1, "a": 2, })", value);
    ASSERT_TRUE(fault);
    EXPECT_EQ(fault->kind, swell::JsonFault::Kind::syntax);
}

TEST(InputJson, DuplicatesInSweepsAndSetValuesAreRefused) {
    EXPECT_EQ(refusal([&] {
                  swell::parse_sweep("s.json", R"({"scene": "b.json",
 "members": [{"set": {"/time/end": 1, "/time/end": 2}}]})");
              }),
              "s.json:2:39: /members/0/set/~1time~1end: expected each key once in an object, found "
              "\"/time/end\" again (first at 2:23)");
    EXPECT_EQ(refusal([&] {
                  swell::parse_set_override(R"(/fluid/eos={"type": "tait", "type": "linear"})");
              }),
              "bad --set /fluid/eos: expected a value without a key twice in one object, found the "
              "key \"type\" twice in one object");
}

TEST(InputJson, TheLocatorRefusesTextDeeperThanTheBound) {
    EXPECT_THROW(swell::JsonLocator(arrays(100000)), std::length_error);
    EXPECT_NO_THROW(swell::JsonLocator(arrays(swell::max_json_depth)));
}
