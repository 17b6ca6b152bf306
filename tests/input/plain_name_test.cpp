// Names that become paths (scene/plain_name.hpp): a scene's, a sweep member's.
#include <gtest/gtest.h>

#include <string>

#include "errors.hpp"
#include "scene/plain_name.hpp"
#include "support/scene_files.hpp"
#include "sweep/sweep_spec.hpp"

namespace {
std::string refusal(const std::string& set) {
    try {
        swell_test::load("tests/scenes/valid_small_2d.json", {set});
    } catch (const swell::InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(PlainName, LettersDigitsUnderscoreAndHyphenOnly) {
    for (const char* good : {"tank", "dam_break-2D", "0"})
        EXPECT_TRUE(swell::is_plain_name(good)) << good;
    for (const char* bad :
         {"", ".", "..", "../../x", "a/b", "/abs", "a b", "a.b", "~", "a\\b", "caf\xc3\xa9"})
        EXPECT_FALSE(swell::is_plain_name(bad)) << bad;
}

TEST(PlainName, DefaultsFromAFilesStemAreMadePlain) {
    EXPECT_EQ(swell::plain_name_from("my scene.v2", "scene"), "my_scene_v2");
    EXPECT_EQ(swell::plain_name_from("..", "scene"), "__");
    EXPECT_EQ(swell::plain_name_from("", "scene"), "scene");
}

TEST(PlainName, ASceneNameThatIsAPathIsRefused) {
    for (const char* name : {"../../x", "/tmp/x", "a b", "..", "runs/x"})
        EXPECT_NE(refusal(std::string("/name=") + name)
                      .find("/name: expected a name of letters, digits, '_' and '-' (it names the "
                            "run folder runs/NAME)"),
                  std::string::npos)
            << name;
    EXPECT_EQ(refusal("/name=fine-name_2"), "");
}

TEST(PlainName, ASweepMembersNameThatIsAPathIsRefused) {
    for (const char* name : {"../x", "a.b", "..", "x/y"}) {
        std::string why;
        try {
            swell::parse_sweep(
                "s.json",
                std::string(R"({"scene": "b.json", "members": [{"name": ")") + name + "\"}]}");
        } catch (const swell::InputError& e) {
            why = e.what();
        }
        EXPECT_NE(why.find("/members/0/name: expected a folder name of letters, digits, '_' and "
                           "'-', found"),
                  std::string::npos)
            << name << ": " << why;
    }
}
