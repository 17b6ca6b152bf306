// `swell bench --skins` (run/bench.hpp): how often a neighbour list kept
// with a skin would be rebuilt. A fully periodic box of fluid moving as one
// at 1 m/s, with no gravity, moves every point by the same v tau a step,
// across the seam too; a skin s is outgrown once a point has moved more than
// s/2, so the rebuilds can be counted by hand. No point is added or removed.
#include <gtest/gtest.h>

#include "run/bench.hpp"
#include "scene/scene_loader.hpp"

TEST(BenchSkins, CountsTheRebuildsOfAUniformStream) {
    const double spacing = 0.02, h = spacing;  // smoothing ratio 1
    const double move = 0.0115 * h;            // v tau, with v = 1 m/s
    auto scene = swell::load_scene(
        SWELL_SOURCE_DIR "/tests/scenes/periodic_streams_2d.json",
        {{"/fluid/smoothing_ratio", 1.0},
         {"/fluid/blocks", swell::Json::parse(R"([{"min": [0, 0], "max": [0.4, 0.4],
                                                   "velocity": [1, 0]}])")},
         {"/time/step", move}});
    swell::BenchOptions options;
    options.steps = 50;
    options.warmup = 0;
    options.skins = true;
    const swell::BenchReport r = swell::bench_scene(scene, options);
    ASSERT_EQ(r.skins.size(), 3u);
    // 0.1 h: half is 0.05 h, passed after 5 moves (0.0575 h): every 5th step.
    // 0.2 h: 0.1 h after 9 (0.1035 h). 0.5 h: 0.25 h after 22 (0.253 h).
    EXPECT_EQ(r.skins[0].rebuilds, 10);
    EXPECT_EQ(r.skins[1].rebuilds, 5);
    EXPECT_EQ(r.skins[2].rebuilds, 2);
    // The pairs such a list holds: ((R + s) / R)^2 in 2D, R = 2 h for the default kernel.
    EXPECT_NEAR(r.skins[1].pairs_factor, (2.2 * 2.2) / 4.0, 1e-12);
    EXPECT_EQ(r.steps_with_store_changes, 0);
}
