// Every placed thing against the domain (scene/placement_check.hpp): refused
// where it cannot be meant, a warning with its place where it may be.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "errors.hpp"
#include "scene/scene_loader.hpp"
#include "simulation/simulation.hpp"
#include "support/refusal.hpp"
#include "support/scene_files.hpp"
#include "sweep/sweep_spec.hpp"

namespace {

const char* const small = "tests/scenes/valid_small_2d.json";

using swell_test::refusal_of;

std::vector<std::string> warnings_of(const std::string& file,
                                     const std::vector<std::string>& sets) {
    return swell_test::load(file, sets).warnings;
}

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "'" << text << "' lacks '" << part << "'";
}

bool is_sweep_file(const std::filesystem::path& p) {
    const std::string name = p.filename().string();
    const std::string suffix = ".sweep.json";
    return name.size() > suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

TEST(PlacementCheck, TheShippedScenesGiveNoWarning) {
    for (const char* folder : {"scenes", "tests/scenes"})
        for (const auto& entry : std::filesystem::recursive_directory_iterator(
                 SWELL_SOURCE_DIR "/" + std::string(folder))) {
            if (entry.path().extension() != ".json" || is_sweep_file(entry.path()) ||
                entry.path().parent_path().filename() == "broken")
                continue;
            const auto file = std::filesystem::relative(entry.path(), SWELL_SOURCE_DIR).string();
            SCOPED_TRACE(file);
            EXPECT_EQ(warnings_of(file, {}), std::vector<std::string>{});
        }
}

// The shipped sweeps (scenes/**/NAME.sweep.json): every member's scene loads
// without a warning, so that a sweep of hours does not carry a typo.
TEST(PlacementCheck, TheShippedSweepsMembersGiveNoWarning) {
    int sweeps = 0;
    for (const auto& entry :
         std::filesystem::recursive_directory_iterator(SWELL_SOURCE_DIR "/scenes")) {
        if (!is_sweep_file(entry.path()))
            continue;
        ++sweeps;
        const swell::SweepSpec spec = swell::load_sweep(entry.path().string());
        for (const auto& m : spec.members) {
            SCOPED_TRACE(m.place);
            EXPECT_EQ(swell::load_scene(spec.scene.string(), m.overrides).warnings,
                      std::vector<std::string>{});
        }
    }
    EXPECT_GE(sweeps, 3);  // table1, table1_extended, table1_rest_walls
}

TEST(PlacementCheck, AFluidBlockOutsideTheDomainIsRefused) {
    EXPECT_TRUE(contains(
        refusal_of(small, {"/fluid/blocks/0/min=[0.5,0.1]", "/fluid/blocks/0/max=[0.7,0.2]"}),
        "/fluid/blocks/0: expected a block in the domain, found all its 50 points "
        "outside it: along x its points run from 0.51 to 0.69, the domain from 0 "
        "to 0.4"));
}

TEST(PlacementCheck, AFluidBlockPartlyOutsideAClosedDomainIsRefused) {
    EXPECT_TRUE(contains(
        refusal_of(small, {"/fluid/blocks/0/max=[0.2,0.5]"}),
        "/fluid/blocks/0: expected the block's points in the domain (no boundary condition lets a "
        "point out, so one outside stops the run at its first step), found 40 of its 184 points "
        "outside it: along y its points run from 0.05 to 0.49, the domain from 0 to 0.4"));
}

TEST(PlacementCheck, AFluidBlockPartlyOutsideAnOpenDomainIsAWarning) {
    const auto w =
        warnings_of(small, {"/fluid/blocks/0/max=[0.2,0.5]", "/boundaries=[{\"type\":\"free\"}]"});
    ASSERT_EQ(w.size(), 1u);
    EXPECT_TRUE(contains(w[0], "/fluid/blocks/0: 40 of its 184 points lie outside the domain"));
    EXPECT_TRUE(contains(w[0], "unless a boundary condition lets them out"));
}

TEST(PlacementCheck, AWallReachingPastAFaceIsAWarningAndOneOutOfReachIsRefused) {
    const auto w = warnings_of(small, {"/walls/0/min=[0,-0.04]"});
    ASSERT_EQ(w.size(), 1u);
    EXPECT_TRUE(contains(w[0], "valid_small_2d.json:"));
    EXPECT_TRUE(contains(w[0],
                         ":37:5: /walls/0: 40 of its 80 points lie outside the domain (along "
                         "y its points run from -0.03 to 0.03, the domain from 0 to 0.4)"));
    EXPECT_TRUE(contains(w[0], "fine for a wall that reaches past a face on purpose"));
    // Behind a face that carries a boundary condition (the floor under a
    // paddle's rows): meant, and no warning; behind another face, still one.
    EXPECT_EQ(
        warnings_of(small, {"/walls/0/min=[0,-0.04]",
                            "/boundaries=[{\"type\":\"wall_patch\",\"face\":\"y-\",\"min\":[0.3,0],"
                            "\"max\":[0.4,0]}]"}),
        std::vector<std::string>{});
    EXPECT_EQ(warnings_of(
                  small, {"/walls/0/min=[0,-0.04]",
                          "/boundaries=[{\"type\":\"wall_patch\",\"face\":\"y+\",\"min\":[0.3,0.4],"
                          "\"max\":[0.4,0.4]}]"})
                  .size(),
              1u);
    // Just outside, within 2h: meant (a wall under a face). Far out: not.
    EXPECT_EQ(refusal_of(small, {"/walls/0/min=[0,-0.04]", "/walls/0/max=[0.4,0]"}), "");
    EXPECT_TRUE(contains(refusal_of(small, {"/walls/0/min=[0,-1]", "/walls/0/max=[0.4,-0.9]"}),
                         "/walls/0: expected a wall block within the kernel's reach (2h = 0.04) of "
                         "the domain, found all its 100 points farther out"));
}

// A body's box over a fluid block: fluid points among the body's, warned
// with how many and where; a body that only touches the block, no warning.
TEST(PlacementCheck, ABodyOverlappingTheFluidIsAWarning) {
    const std::string body =
        "/bodies=[{\"boxes\":[{\"min\":[0.1,MIN],\"max\":[0.16,MAX]}],"
        "\"density\":500}]";
    auto at = [&](const std::string& min, const std::string& max) {
        std::string s = body;
        s.replace(s.find("MIN"), 3, min);
        s.replace(s.find("MAX"), 3, max);
        return s;
    };
    const auto w = warnings_of(small, {at("0.16", "0.24")});
    ASSERT_EQ(w.size(), 1u);
    EXPECT_TRUE(contains(w[0],
                         "/bodies/0/boxes/0: overlaps /fluid/blocks/0 (x from 0.1 to 0.16, "
                         "y from 0.16 to 0.2): 6 of its fluid points lie inside the body"));
    EXPECT_EQ(warnings_of(small, {at("0.2", "0.26")}), std::vector<std::string>{});
}

TEST(PlacementCheck, TanksAreCheckedByTheirWalls) {
    EXPECT_TRUE(
        contains(refusal_of(small, {"/tanks=[{\"min\":[2,2],\"max\":[3,3]}]"}),
                 "/tanks/0: expected a tank within the kernel's reach (2h = 0.04) of the domain"));
    const auto w = warnings_of(small, {"/tanks=[{\"min\":[0,0],\"max\":[0.4,0.4]}]"});
    ASSERT_EQ(w.size(), 1u);
    // Its walls around the whole domain: every one of them outside, and meant.
    EXPECT_TRUE(
        contains(w[0], "--set /tanks: /tanks/0: 128 of its 128 points lie outside the domain"));
}

TEST(PlacementCheck, BodiesOutsideAreRefusedAndPartlyOutsideWarned) {
    const std::string body =
        "/bodies=[{\"boxes\":[{\"min\":[0.3,0.3],\"max\":[0.36,0.36]},{\"min\":[MIN],\"max\":["
        "MAX]}],\"density\":500}]";
    auto with = [&](const std::string& min, const std::string& max) {
        std::string s = body;
        s.replace(s.find("MIN"), 3, min);
        s.replace(s.find("MAX"), 3, max);
        return s;
    };
    EXPECT_TRUE(
        contains(refusal_of(small, {"/bodies=[{\"boxes\":[{\"min\":[1,1],\"max\":[1.1,1.1]}],"
                                    "\"density\":500}]"}),
                 "/bodies/0: expected a body in the domain, found all its 25 points "
                 "outside it"));
    const auto w = warnings_of(small, {with("0.36,0.3", "0.46,0.36")});
    ASSERT_EQ(w.size(), 1u);
    EXPECT_TRUE(contains(w[0],
                         "/bodies/0: 9 of its 24 points lie outside the domain (along x its "
                         "points run from 0.37 to 0.45"));
}

TEST(PlacementCheck, AProbeOutsideTheDomainIsRefused) {
    EXPECT_TRUE(
        contains(refusal_of(small, {"/probes/pressure=[{\"point\":[0.1,0.1]},{\"point\":[0.1,"
                                    "0.45]}]"}),
                 "/probes/pressure/1/point: expected a point in the domain (min [0,0], max "
                 "[0.4,0.4]), found [0.1,0.45], outside along y"));
}

TEST(PlacementCheck, ABoundaryRectangleBeyondTheFacesEdgeIsRefused) {
    EXPECT_TRUE(
        contains(refusal_of("tests/scenes/channel_body_2d.json",
                            {"/boundaries/0/min=[-0.4,0.3]", "/boundaries/0/max=[-0.4,0.5]"}),
                 "/boundaries/0: boundary 'inflow' from"));
    EXPECT_TRUE(
        contains(refusal_of("tests/scenes/channel_body_2d.json",
                            {"/boundaries/0/min=[-0.4,0.3]", "/boundaries/0/max=[-0.4,0.5]"}),
                 "expected the rectangle to overlap the face along y (the domain runs from "
                 "-0.2 to 0.2), found it from 0.3 to 0.5, beyond the face's edge"));
}

TEST(PlacementCheck, APeriodicAxisShorterThanThreeSupportRadiiIsRefused) {
    EXPECT_TRUE(contains(
        refusal_of(small, {"/fluid/spacing=0.1", "/walls=[]", "/fluid/blocks/0/min=[0,0.1]",
                           "/fluid/blocks/0/max=[0.4,0.2]",
                           "/boundaries=[{\"type\":\"periodic\",\"x\":true}]"}),
        "--set /boundaries: /boundaries/0: expected the periodic axis x at least 3 support radii "
        "long (0.6), found the domain 0.4 long along it"));
}
