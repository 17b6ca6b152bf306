#include "run/run_outputs.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <sstream>

#include "errors.hpp"
#include "output/sample_schedule.hpp"
#include "run/run_folder.hpp"

namespace swell {

namespace fs = std::filesystem;

OutputSettings OutputSettings::from(const Json& scene) {
    const Json& output = scene["output"];
    OutputSettings s;
    s.frame_every = output["every"].get<double>();
    s.vtk = output["vtk"].get<bool>();
    s.checkpoint_times = output["checkpoint_times"].get<std::vector<double>>();
    std::sort(s.checkpoint_times.begin(), s.checkpoint_times.end());
    s.checkpoint_every_steps = output["checkpoint_every_steps"].get<long long>();
    s.checkpoint_every_seconds = output["checkpoint_every_seconds"].get<double>();
    s.final_checkpoint = output["final_checkpoint"].get<bool>();
    s.progress_seconds = output["progress_seconds"].get<double>();
    s.probe_every = scene["probes"]["every"].get<double>();
    return s;
}

namespace {

Json to_json(const PointLedger& l) {
    return {{"spawned", l.spawned},
            {"to_fluid", l.to_fluid},
            {"to_ghost", l.to_ghost},
            {"removed", l.removed}};
}

PointLedger ledger_from(const Json& j) {
    return PointLedger{j.at("spawned"), j.at("to_fluid"), j.at("to_ghost"), j.at("removed")};
}

}  // namespace

RunRecord RunRecord::read(const Json& run, const fs::path& checkpoint) {
    try {
        return RunRecord{run.at("series").get<SeriesLengths>(),
                         run.at("frames").get<std::vector<VtkSeries::Entry>>(),
                         RunStart{run.at("start").at("fluid").get<std::size_t>(),
                                  ledger_from(run.at("start").at("ledger"))}};
    } catch (const std::exception& e) {
        throw InputError("checkpoint " + checkpoint.string() +
                         ": expected a run record (the series files' lengths, the frames and "
                         "where the run began), found " +
                         run.dump() + " (" + e.what() + ")");
    }
}

// series.csv: a row per frame of the run's totals.
class SeriesCsv {
  public:
    SeriesCsv(const fs::path& file, const std::optional<SeriesLengths>& resume,
              const WallCrossings& walls)
        // Then four running sums of the boundaries' point balance, and for
        // each wall those of the fluid points that crossed into it (a leak)
        // and that /fluid/no_penetration held back (walls/wall_crossings.hpp).
        : out_(file,
               "time,step,time_step,fluid_points,wall_points,ghost_points,rigid_points,"
               "total_mass,kinetic_energy,max_density_deviation,mean_density_deviation,"
               "ghosts_spawned,points_in,points_out,ghosts_removed" +
                   crossing_columns(walls),
               resume) {}
    void write(const Simulation& s) {
        const auto& p = s.particles();
        const PointLedger& l = s.point_ledger();
        std::ostringstream row;
        // time_step: the step that ended at this time (it changes under step_rule "cfl").
        row << s.time() << ',' << s.steps() << ',' << s.time_step() << ',' << p.count(Kind::Fluid)
            << ',' << p.count(Kind::Wall) << ',' << p.count(Kind::Ghost) << ','
            << p.count(Kind::Rigid) << ',' << s.total_mass() << ',' << s.kinetic_energy() << ','
            << s.max_density_deviation() << ',' << s.mean_density_deviation() << ',' << l.spawned
            << ',' << l.to_fluid << ',' << l.to_ghost << ',' << l.removed;
        const WallCrossings& walls = s.wall_crossings();
        for (std::size_t k = 0; k < walls.names().size(); ++k)
            row << ',' << walls.crossed()[k] << ',' << walls.held_back()[k];
        out_.write_row(row.str());
    }
    void record(SeriesLengths& lengths) const { out_.record(lengths); }

  private:
    static std::string crossing_columns(const WallCrossings& walls) {
        std::string columns;
        for (const std::string& name : walls.names())
            columns += ",crossed_" + name + ",held_back_" + name;
        return columns;
    }
    SeriesFile out_;
};

namespace {

std::optional<SeriesLengths> lengths_of(const std::optional<RunRecord>& record) {
    return record ? std::optional<SeriesLengths>(record->series) : std::nullopt;
}

}  // namespace

RunOutputs::RunOutputs(const fs::path& folder, const Json& scene, Simulation& simulation,
                       const OutputSettings& settings, const std::optional<RunRecord>& record,
                       const RunStart& start, spdlog::logger& log, bool quiet)
    : folder_(folder),
      scene_(scene),
      simulation_(simulation),
      settings_(settings),
      start_(start),
      log_(log),
      started_(std::chrono::steady_clock::now()),
      frames_(folder),
      series_(std::make_unique<SeriesCsv>(folder / "series.csv", lengths_of(record),
                                          simulation.wall_crossings())),
      probes_(scene["probes"], folder / "probes.csv", simulation, lengths_of(record)),
      body_series_(simulation, folder, settings.probe_every, lengths_of(record)),
      progress_(simulation.time(), simulation.steps(), simulation.end_time(),
                settings.progress_seconds, quiet),
      last_rolling_step_(simulation.steps()) {  // nothing new to save yet
    if (record) {
        // The checkpoint's step was written (or not due) before the checkpoint.
        frames_.resume(record->frames);
        last_written_step_ = simulation.steps();
        next_frame_ =
            next_sample_time(settings.frame_every, simulation.time(), 1e-9 * settings.frame_every);
    }
    // Checkpoints at the scene's times (the first step that reaches each).
    // After --from, a time the state is at is saved again; a resumed run saved it already.
    const double slack = 1e-9 * simulation.time_step();
    const auto& times = settings_.checkpoint_times;
    while (next_checkpoint_ < times.size() &&
           (record ? times[next_checkpoint_] - slack <= simulation.time()
                   : times[next_checkpoint_] < simulation.time() - slack))
        ++next_checkpoint_;
}

RunOutputs::~RunOutputs() = default;

double RunOutputs::elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

// Frames at t = 0, every `frame_every` of simulated time, and at the end.
void RunOutputs::write_frame_if_due(bool force) {
    const double every = settings_.frame_every;
    const bool due = every > 0 && simulation_.time() + 1e-9 * every >= next_frame_;
    if (!(force || due) || last_written_step_ == simulation_.steps())
        return;
    if (settings_.vtk)
        frames_.write_frame(simulation_.particles(), simulation_.time());
    series_->write(simulation_);
    last_written_step_ = simulation_.steps();
    if (every > 0)
        while (next_frame_ <= simulation_.time() + 1e-9 * every)
            next_frame_ += every;
}

void RunOutputs::save_due_checkpoints() {
    const double slack = 1e-9 * simulation_.time_step();
    const auto& times = settings_.checkpoint_times;
    while (next_checkpoint_ < times.size() &&
           simulation_.time() >= times[next_checkpoint_] - slack) {
        const fs::path file =
            folder_ / ("checkpoint_t" + Json(times[next_checkpoint_]).dump() + ".checkpoint");
        simulation_.write_checkpoint(file, scene_);
        log_.info("checkpoint at step {}, t = {} s: {}", simulation_.steps(), simulation_.time(),
                  file.string());
        ++next_checkpoint_;
    }
}

// Rolling checkpoints: the state after this step's outputs, with where each
// output stood, so that a resume cuts them back to exactly here.
void RunOutputs::write_rolling() {
    SeriesLengths lengths;
    series_->record(lengths);
    probes_.record(lengths);
    body_series_.record(lengths);
    const Json run = {{"series", lengths},
                      {"frames", frames_.entries()},
                      {"start", {{"fluid", start_.fluid}, {"ledger", to_json(start_.ledger)}}}};
    last_rolling_ = run_folder::rolling_checkpoint(folder_, simulation_.steps());
    simulation_.write_checkpoint(last_rolling_, scene_, run);
    // Only now that the new one is whole may the older ones go.
    run_folder::keep_newest_rolling_checkpoints(folder_, 2);
    last_rolling_step_ = simulation_.steps();
    last_rolling_seconds_ = elapsed();
}

bool RunOutputs::rolling_due() const {
    if (simulation_.steps() == last_rolling_step_)
        return false;
    if (settings_.checkpoint_every_steps > 0 &&
        simulation_.steps() % settings_.checkpoint_every_steps == 0)
        return true;
    return settings_.checkpoint_every_seconds > 0 &&
           elapsed() - last_rolling_seconds_ >= settings_.checkpoint_every_seconds;
}

void RunOutputs::at_start() {
    save_due_checkpoints();
    write_frame_if_due(true);
    probes_.sample(simulation_, true);
    body_series_.write(simulation_, true);
}

void RunOutputs::after_step(bool last_step) {
    save_due_checkpoints();
    write_frame_if_due(false);
    probes_.sample(simulation_);
    body_series_.write(simulation_);
    progress_.update(simulation_.time(), simulation_.steps());
    if (!last_step && rolling_due())
        write_rolling();
}

void RunOutputs::at_end() {
    write_frame_if_due(true);
    probes_.sample(simulation_, true);
    body_series_.write(simulation_, true);
    finish_progress();
    if (settings_.final_checkpoint)
        simulation_.write_checkpoint(folder_ / "final.checkpoint", scene_);
}

void RunOutputs::at_interruption() {
    if (last_rolling_step_ != simulation_.steps() || last_rolling_.empty())
        write_rolling();
    finish_progress();
}

void RunOutputs::write_failed_state() {
    if (settings_.vtk)
        frames_.write_frame(simulation_.particles(), simulation_.time());
}

void RunOutputs::finish_progress() {
    progress_.finish(simulation_.time(), simulation_.steps());
}

}  // namespace swell
