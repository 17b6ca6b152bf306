// What a run folder holds, by name, and what `swell run --resume` and
// `swell sweep` read from one: its status and its rolling checkpoints.
//
// Rolling checkpoints are rolling_STEP.checkpoint (STEP zero-padded to nine
// digits): written every N steps or S seconds of wall time, and at an
// interruption, each with a record of where the series files stood (the
// "run" section of its header), so that a resume can cut them back. The two
// newest are kept; a run that finishes removes them (final.checkpoint is its
// end state).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "simulation/checkpoint_file.hpp"

namespace swell::run_folder {

inline constexpr const char* resolved_scene = "scene.resolved.json";
inline constexpr const char* summary = "summary.json";
inline constexpr const char* log = "log.txt";

struct RollingCheckpoint {
    std::int64_t step = 0;
    std::filesystem::path file;
};

std::filesystem::path rolling_checkpoint(const std::filesystem::path& folder, std::int64_t step);

// The folder's rolling checkpoints, oldest first (by step, not by name).
std::vector<RollingCheckpoint> rolling_checkpoints(const std::filesystem::path& folder);

// Removes every rolling checkpoint but the `keep` newest.
void keep_newest_rolling_checkpoints(const std::filesystem::path& folder, std::size_t keep);

// Removes the rolling checkpoints after `step` (a resume from an older one
// because the newest did not read back: the run writes them again).
void remove_rolling_checkpoints_after(const std::filesystem::path& folder, std::int64_t step);

void remove_rolling_checkpoints(const std::filesystem::path& folder);

// Removes NAME.tmp files left by a whole-file write that was killed before
// its rename, in the folder and its frames/ folder.
void remove_unfinished_writes(const std::filesystem::path& folder);

// The "status" of the folder's summary.json ("finished", "failed",
// "interrupted"), or empty when there is no summary (a run that is still
// going, or that was killed). Throws InputError when the summary is not the
// JSON object a run writes.
std::optional<std::string> run_status(const std::filesystem::path& folder);

// Checks, before the scene is loaded, that `folder` can be resumed: it holds
// the resolved scene, its run did not finish, and it has a rolling
// checkpoint. Returns the resolved scene's path. Throws InputError naming
// the file, what was expected and what was found.
std::filesystem::path resumable_scene(const std::filesystem::path& folder);

struct ResumePoint {
    RollingCheckpoint checkpoint;
    CheckpointContents contents;
    std::vector<std::string> skipped;  // newer checkpoints that did not read back, and why
};

// The newest rolling checkpoint that reads back whole (checksum and all);
// an older one when the newest is damaged. Throws InputError listing each
// file's refusal when none does.
ResumePoint newest_resume_point(const std::filesystem::path& folder);

}  // namespace swell::run_folder
