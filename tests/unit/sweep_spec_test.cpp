// Sweep files: the members a list or a grid makes, their names, and their
// overrides in order (the sweep's "set" first, then the member's own).
#include <gtest/gtest.h>

#include "errors.hpp"
#include "sweep/sweep_spec.hpp"

namespace {

std::string overrides_of(const swell::SweepMember& m) {
    std::string out;
    for (const auto& o : m.overrides)
        out += (out.empty() ? "" : " ") + o.pointer + "=" + o.value.dump();
    return out;
}

std::string refusal(const std::string& text) {
    try {
        swell::parse_sweep("dir/s.json", text);
        return "";
    } catch (const swell::InputError& e) {
        return e.what();
    }
}

}  // namespace

TEST(SweepSpec, AListOfMembersKeepsItsOrderAndNames) {
    const auto spec = swell::parse_sweep("dir/s.json", R"({
        "scene": "base.json", "set": {"/time/end": 1},
        "members": [{"name": "soft", "set": {"/a": 1}}, {"set": {"/a": 2, "/b": "x"}}, {}]})");
    EXPECT_EQ(spec.scene, std::filesystem::path("dir/base.json"));
    ASSERT_EQ(spec.members.size(), 3u);
    EXPECT_EQ(spec.members[0].name, "soft");
    EXPECT_EQ(spec.members[1].name, "member_001");
    EXPECT_EQ(spec.members[2].name, "member_002");
    EXPECT_EQ(overrides_of(spec.members[0]), "/time/end=1 /a=1");
    EXPECT_EQ(overrides_of(spec.members[1]), "/time/end=1 /a=2 /b=\"x\"");
    EXPECT_EQ(overrides_of(spec.members[2]), "/time/end=1");
    EXPECT_EQ(spec.members[1].place, "dir/s.json:3:57: /members/1");
}

TEST(SweepSpec, AGridIsTheProductWithTheLastPointerFastest) {
    const auto spec = swell::parse_sweep(
        "/abs/s.json",
        R"({"scene": "/x/base.json", "grid": {"/b": [1, 2, 3], "/a": [true, false]}})");
    EXPECT_EQ(spec.scene, std::filesystem::path("/x/base.json"));
    ASSERT_EQ(spec.members.size(), 6u);
    const char* expected[] = {"/a=true /b=1",  "/a=true /b=2",  "/a=true /b=3",
                              "/a=false /b=1", "/a=false /b=2", "/a=false /b=3"};
    for (std::size_t k = 0; k < 6; ++k) {
        EXPECT_EQ(overrides_of(spec.members[k]), expected[k]) << k;
        EXPECT_EQ(spec.members[k].name, "member_00" + std::to_string(k));
    }
}

TEST(SweepSpec, MistakesAreNamedWithTheirPlace) {
    EXPECT_EQ(refusal("[1]"),
              "dir/s.json:1:1: /: expected the sweep to be an object, found an "
              "array [1]");
    EXPECT_EQ(refusal(R"({"scene": 3, "grid": {"/a": [1]}})"),
              "dir/s.json:1:11: /scene: expected the base scene's file name, found 3");
    EXPECT_EQ(refusal(R"({"scene": "b.json", "members": []})"),
              "dir/s.json:1:32: /members: expected a non-empty list of members, found an array []");
    EXPECT_EQ(refusal(R"({"scene": "b.json", "members": [{"nmae": "x"}]})"),
              "dir/s.json:1:34: /members/0/nmae: unknown key 'nmae'; valid keys: name, set");
    EXPECT_EQ(refusal(R"({"scene": "b.json", "set": [], "grid": {"/a": [1]}})"),
              "dir/s.json:1:28: /set: expected an object of /json/pointer: value, found an array "
              "[]");
    EXPECT_EQ(refusal(R"({"scene": "b.json", "grid": {"/a//b": [1]}})"),
              "dir/s.json:1:30: /grid/~1a~1~1b: expected a JSON pointer into the scene such as "
              "/time/end, found '/a//b'");
}
