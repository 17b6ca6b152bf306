// A run stopped between steps and resumed (run_scene with RunOptions::resume)
// writes what an uninterrupted run writes, byte for byte, and its summary
// counts the point balance and the tracking error over the whole run.
// (tests/cli/interrupt_resume.sh does the same with real signals at any step.)
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "run/interruption.hpp"
#include "run/run_folder.hpp"
#include "run/runner.hpp"
#include "scene/scene_loader.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;

namespace {

const std::vector<swell::SetOverride> outputs = {
    {"/output/every", 0.005}, {"/output/vtk", true}, {"/output/final_checkpoint", true},
    {"/probes/front", "x"},   {"/time/end", 0.05},
};

std::string bytes_of(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

nlohmann::json summary_of(const fs::path& folder) {
    return nlohmann::json::parse(bytes_of(folder / "summary.json"));
}

swell::RunResult run(const fs::path& folder, std::vector<swell::SetOverride> extra = {},
                     bool resume = false) {
    swell::RunOptions options;
    options.out = folder;
    options.quiet = true;
    options.resume = resume;
    auto overrides = outputs;
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    auto scene = resume ? swell::load_scene((folder / "scene.resolved.json").string())
                        : swell::load_scene(SWELL_SOURCE_DIR "/tests/scenes/channel_body_2d.json",
                                            overrides);
    return swell::run_scene(scene, options);
}

void expect_same_outputs(const fs::path& a, const fs::path& b) {
    for (const char* f :
         {"series.csv", "probes.csv", "board.csv", "particles.pvd", "final.checkpoint"})
        EXPECT_EQ(bytes_of(a / f), bytes_of(b / f)) << f;
    for (const auto& frame : fs::directory_iterator(a / "frames"))
        EXPECT_EQ(bytes_of(frame.path()), bytes_of(b / "frames" / frame.path().filename()))
            << frame.path().filename();
    const auto sa = summary_of(a), sb = summary_of(b);
    EXPECT_EQ(sb["status"], "finished");
    EXPECT_EQ(sa["point_balance"], sb["point_balance"]);
    EXPECT_EQ(sa["bodies"], sb["bodies"]);  // the tracking error over every controlled step
    EXPECT_EQ(sa["simulated_time"], sb["simulated_time"]);
    EXPECT_TRUE(swell::run_folder::rolling_checkpoints(b).empty());
}

}  // namespace

// A signal before the first step: the run stops at step 0 with a checkpoint.
TEST(Resume, FromAnInterruptionBeforeTheFirstStep) {
    const fs::path work = swell_test::scratch_folder();
    fs::remove_all(work / "whole");
    fs::remove_all(work / "parts");
    run(work / "whole");

    swell::request_interrupt(SIGTERM);
    const swell::RunResult stopped = run(work / "parts");
    swell::clear_interrupt();
    EXPECT_EQ(stopped.interrupted_by, SIGTERM);
    EXPECT_EQ(stopped.steps, 0);
    EXPECT_EQ(stopped.checkpoint.filename(), "rolling_000000000.checkpoint");
    const auto summary = summary_of(work / "parts");
    EXPECT_EQ(summary["status"], "interrupted");
    EXPECT_EQ(summary["interrupted_by"], "SIGTERM");
    EXPECT_FALSE(fs::exists(work / "parts" / "final.checkpoint"));

    const swell::RunResult resumed = run(work / "parts", {}, /*resume=*/true);
    EXPECT_EQ(resumed.interrupted_by, 0);
    EXPECT_EQ(summary_of(work / "parts")["step_at_start"], 0);
    expect_same_outputs(work / "whole", work / "parts");
}

// Rolling checkpoints every 2 ms of wall time: the newest two stay, the
// signal comes from another thread at whatever step, and the run resumed
// from the checkpoint it wrote ends as the whole one.
TEST(Resume, FromRollingCheckpointsByWallTime) {
    const fs::path work = swell_test::scratch_folder();
    fs::remove_all(work / "whole");
    fs::remove_all(work / "parts");
    const std::vector<swell::SetOverride> by_time = {{"/output/checkpoint_every_seconds", 0.002},
                                                     {"/time/end", 0.15}};
    run(work / "whole", by_time);

    std::thread signaller([&] {
        for (int k = 0;
             k < 60000 && swell::run_folder::rolling_checkpoints(work / "parts").size() < 2; ++k)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        swell::request_interrupt(SIGINT);
    });
    const swell::RunResult stopped = run(work / "parts", by_time);
    signaller.join();
    swell::clear_interrupt();
    ASSERT_EQ(stopped.interrupted_by, SIGINT) << "the run ended before the signal";
    const auto kept = swell::run_folder::rolling_checkpoints(work / "parts");
    ASSERT_EQ(kept.size(), 2u);
    EXPECT_EQ(kept[1].step, stopped.steps);  // the one written at the signal
    EXPECT_LT(kept[0].step, kept[1].step);

    run(work / "parts", {}, /*resume=*/true);
    expect_same_outputs(work / "whole", work / "parts");
}
