// A whole run: the run folder, the resolved scene, frames, series, progress
// and the summary, around the Simulation's time loop.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "scene/scene_loader.hpp"

namespace swell {

struct RunOptions {
    std::filesystem::path out;   // run folder; empty = runs/<scene name>
    bool strict = false;         // refuse a time step over the stability limits
    bool quiet = false;          // the console gets warnings and errors only: no progress, no info
    std::filesystem::path from;  // a checkpoint to continue from; empty = start at t = 0
    // Continue the run in `out` (which must be set) from its newest rolling
    // checkpoint: the scene must be the folder's scene.resolved.json, the
    // series files are cut back to the checkpoint and appended to.
    bool resume = false;
};

struct RunResult {
    std::filesystem::path folder;
    long long steps = 0;
    double wall_seconds = 0;
    int interrupted_by = 0;            // SIGINT or SIGTERM when the run stopped early, else 0
    std::filesystem::path checkpoint;  // then the rolling checkpoint it continues from
};

class Simulation;

// The time step against the stability limits, as a run checks it before its
// first step (and `swell validate` too): over them, refused with `strict`
// (SceneError at /time/step, with the file, line and column the scene gave
// it, or the --set that did), else a warning saying the same; within them,
// a note for the log.
struct TimeStepCheck {
    std::optional<std::string> warning;
    std::string note;
};
TimeStepCheck check_time_step(const Simulation& simulation, bool strict, const SceneSource& source);

// Runs the scene to its end time, or until SIGINT or SIGTERM (see
// run/interruption.hpp): then it stops after the step in progress, writes a
// rolling checkpoint, closes the series and returns with `interrupted_by`
// set; summary.json says "interrupted". Throws InputError before the first
// step (bad scene or plugin, a folder that cannot be resumed) and RunError
// after (blow-up, I/O); the log and the summary are written either way.
RunResult run_scene(LoadedScene& scene, const RunOptions& options);

}  // namespace swell
