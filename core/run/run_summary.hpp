// summary.json: how a run ended and what it measured (status, steps, speed,
// the bodies' tracking, the point balance, the walls' crossings, the phases'
// times), with the same lines in the run's log.
#pragma once

#include <filesystem>
#include <string>

#include "run/run_outputs.hpp"
#include "run/runner.hpp"

namespace spdlog {
class logger;
}

namespace swell {

// What the time loop leaves for the summary.
struct RunEnd {
    std::string failure;     // the RunError's message; empty if none
    int interrupted_by = 0;  // the signal, if interrupted
    std::size_t frames = 0;
    std::filesystem::path last_rolling;  // the rolling checkpoint an interrupted run resumes from
    double point_steps = 0;              // points advanced, summed over this run's steps
    std::int64_t step_at_start = 0;      // of this process: not 0 after --from or --resume
    double wall_seconds = 0;
};

Json run_summary(const std::string& scene_name, const Simulation& simulation,
                 const RunOptions& options, const std::filesystem::path& resumed_from,
                 const RunStart& start, const RunEnd& end, spdlog::logger& log);

}  // namespace swell
