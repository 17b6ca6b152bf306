// A run folder's rolling checkpoints (found by step, pruned to the newest
// two, cut after a step), its status, and what --resume refuses.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "errors.hpp"
#include "run/run_folder.hpp"
#include "simulation/checkpoint_file.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;
namespace rf = swell::run_folder;

namespace {

fs::path fresh_folder() {
    const fs::path folder = swell_test::scratch_folder() / "run";
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder;
}

void write_text(const fs::path& file, const std::string& text) {
    std::ofstream(file, std::ios::binary) << text;
}

void write_rolling(const fs::path& folder, std::int64_t step, bool with_run_record = true) {
    swell::CheckpointContents c;
    c.header["step"] = step;
    if (with_run_record)
        c.header["run"] = {{"series", nlohmann::json::object()}};
    swell::write_checkpoint_file(rf::rolling_checkpoint(folder, step), c);
}

std::vector<std::int64_t> steps(const fs::path& folder) {
    std::vector<std::int64_t> out;
    for (const auto& c : rf::rolling_checkpoints(folder))
        out.push_back(c.step);
    return out;
}

std::string refusal(const fs::path& folder) {
    try {
        rf::resumable_scene(folder);
        return "";
    } catch (const swell::InputError& e) {
        return e.what();
    }
}

}  // namespace

TEST(RunFolder, RollingCheckpointsAreOrderedByStepAndPrunedToTheNewest) {
    const fs::path folder = fresh_folder();
    for (const std::int64_t step : {20, 1000000000, 5, 999999999})
        write_rolling(folder, step);
    write_text(folder / "final.checkpoint", "");        // not rolling
    write_text(folder / "rolling_12x.checkpoint", "");  // not a step
    write_text(folder / "rolling_000000030.checkpoint.tmp", "");
    EXPECT_EQ(rf::rolling_checkpoint(folder, 5).filename(), "rolling_000000005.checkpoint");
    EXPECT_EQ(steps(folder), (std::vector<std::int64_t>{5, 20, 999999999, 1000000000}));
    rf::keep_newest_rolling_checkpoints(folder, 2);
    EXPECT_EQ(steps(folder), (std::vector<std::int64_t>{999999999, 1000000000}));
    rf::remove_rolling_checkpoints_after(folder, 999999999);
    EXPECT_EQ(steps(folder), (std::vector<std::int64_t>{999999999}));
    rf::remove_unfinished_writes(folder);
    EXPECT_FALSE(fs::exists(folder / "rolling_000000030.checkpoint.tmp"));
    EXPECT_TRUE(fs::exists(folder / "final.checkpoint"));
    rf::remove_rolling_checkpoints(folder);
    EXPECT_TRUE(steps(folder).empty());
}

TEST(RunFolder, StatusComesFromTheSummary) {
    const fs::path folder = fresh_folder();
    EXPECT_EQ(rf::run_status(folder), std::nullopt);
    write_text(folder / "summary.json", R"({"status": "interrupted", "steps": 3})");
    EXPECT_EQ(rf::run_status(folder), "interrupted");
    write_text(folder / "summary.json", "{\"status\": ");
    EXPECT_THROW(rf::run_status(folder), swell::InputError);
    write_text(folder / "summary.json", "[1, 2]");
    EXPECT_THROW(rf::run_status(folder), swell::InputError);
}

TEST(RunFolder, ResumeRefusesWhatItCannotContinue) {
    const fs::path folder = fresh_folder();
    EXPECT_NE(refusal(folder / "nothing").find("expected a run folder, found no folder"),
              std::string::npos);
    EXPECT_NE(refusal(folder).find("expected " + (folder / "scene.resolved.json").string() +
                                   " (the scene every run writes first), found no such file"),
              std::string::npos);
    write_text(folder / "scene.resolved.json", "{}");
    EXPECT_NE(refusal(folder).find("expected a rolling checkpoint"), std::string::npos);
    write_rolling(folder, 10);
    EXPECT_EQ(refusal(folder), "");
    write_text(folder / "summary.json", R"({"status": "finished"})");
    EXPECT_NE(refusal(folder).find("summary.json says the run finished; expected an interrupted "
                                   "run"),
              std::string::npos);
}

// The newest that reads back whole: a damaged newest one is skipped, with its reason.
TEST(RunFolder, TheResumePointFallsBackPastADamagedCheckpoint) {
    const fs::path folder = fresh_folder();
    write_rolling(folder, 10);
    write_rolling(folder, 20);
    write_rolling(folder, 30, /*with_run_record=*/false);  // not a run's: e.g. copied in
    {
        std::fstream f(rf::rolling_checkpoint(folder, 20),
                       std::ios::binary | std::ios::in | std::ios::out);
        f.seekp(30);
        f.put('#');
    }
    const rf::ResumePoint p = rf::newest_resume_point(folder);
    EXPECT_EQ(p.checkpoint.step, 10);
    EXPECT_EQ(p.contents.header["step"], 10);
    ASSERT_EQ(p.skipped.size(), 2u);
    EXPECT_NE(p.skipped[0].find("expected a run record"), std::string::npos) << p.skipped[0];
    EXPECT_NE(p.skipped[1].find("checksum does not match"), std::string::npos) << p.skipped[1];

    fs::remove(rf::rolling_checkpoint(folder, 10));
    try {
        rf::newest_resume_point(folder);
        FAIL() << "no checkpoint reads back, and none was refused";
    } catch (const swell::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no rolling checkpoint reads back whole"),
                  std::string::npos);
    }
}
