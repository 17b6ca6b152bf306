// What a run writes while it runs, and when: frames (VTK and the series row
// with each), probes, the bodies' series, progress, the scene's checkpoints
// and the rolling checkpoints a resume continues from. run_scene's time loop
// calls it at the start, after each step, and at the end; destroying it
// closes every series file (before the summary says they are complete).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "output/progress.hpp"
#include "output/series_file.hpp"
#include "output/vtk_writer.hpp"
#include "run/body_series.hpp"
#include "run/probes.hpp"
#include "simulation/simulation.hpp"

namespace spdlog {
class logger;
}

namespace swell {

// The scene's /output section, read once.
struct OutputSettings {
    double frame_every = 0;  // s of simulated time between frames; 0: start and end only
    bool vtk = true;
    std::vector<double> checkpoint_times;  // sorted
    long long checkpoint_every_steps = 0;  // rolling checkpoints; 0: by steps never
    double checkpoint_every_seconds = 0;   // rolling checkpoints; 0: by wall time never
    bool final_checkpoint = true;
    double progress_seconds = 0;
    double probe_every = 0;  // /probes/every

    static OutputSettings from(const Json& resolved_scene);
};

// Where a run began, for its summary's point balance: this process's start,
// or for a resumed run where the run it continues began.
struct RunStart {
    std::size_t fluid = 0;
    PointLedger ledger;
};

// A resumed run's record of its outputs at its checkpoint: each series
// file's length, the frames, and where the run began.
struct RunRecord {
    SeriesLengths series;
    std::vector<VtkSeries::Entry> frames;
    RunStart start;

    // From a rolling checkpoint's "run" header; InputError naming the file otherwise.
    static RunRecord read(const Json& run, const std::filesystem::path& checkpoint);
};

class SeriesCsv;

class RunOutputs {
  public:
    RunOutputs(const std::filesystem::path& folder, const Json& resolved_scene,
               Simulation& simulation, const OutputSettings& settings,
               const std::optional<RunRecord>& record, const RunStart& start, spdlog::logger& log,
               bool quiet);
    ~RunOutputs();

    // Before the first step of a new run (a resumed run wrote these already).
    void at_start();
    // After every step; `last_step` leaves out the rolling checkpoint (the
    // end's rows come next, and a run that reached its end is finished).
    void after_step(bool last_step);
    // The run reached its end: the forced last rows and final.checkpoint.
    void at_end();
    // Interrupted: a rolling checkpoint of this step unless one was just written.
    void at_interruption();
    // The run failed: the state that failed, as a frame.
    void write_failed_state();
    void finish_progress();

    std::size_t frames() const { return frames_.frames(); }
    const std::filesystem::path& last_rolling_checkpoint() const { return last_rolling_; }

  private:
    void write_frame_if_due(bool force);
    void save_due_checkpoints();
    bool rolling_due() const;
    void write_rolling();
    double elapsed() const;

    std::filesystem::path folder_;
    const Json& scene_;
    Simulation& simulation_;
    OutputSettings settings_;
    RunStart start_;
    spdlog::logger& log_;
    std::chrono::steady_clock::time_point started_;

    VtkSeries frames_;
    std::unique_ptr<SeriesCsv> series_;
    Probes probes_;
    BodySeries body_series_;
    Progress progress_;

    double next_frame_ = 0;
    long long last_written_step_ = -1;
    std::size_t next_checkpoint_ = 0;
    std::int64_t last_rolling_step_ = 0;
    double last_rolling_seconds_ = 0;
    std::filesystem::path last_rolling_;
};

}  // namespace swell
