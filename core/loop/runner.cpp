#include "loop/runner.hpp"

#include <spdlog/sinks/sink.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "errors.hpp"
#include "loop/interruption.hpp"
#include "loop/run_folder.hpp"
#include "loop/simulation.hpp"
#include "output/atomic_file.hpp"
#include "output/body_series.hpp"
#include "output/probes.hpp"
#include "output/progress.hpp"
#include "output/run_log.hpp"
#include "output/sample_schedule.hpp"
#include "output/series_file.hpp"
#include "output/vtk_writer.hpp"
#include "swell/version.hpp"

namespace swell {

namespace fs = std::filesystem;

namespace {

class SeriesCsv {
  public:
    SeriesCsv(const fs::path& file, const std::optional<SeriesLengths>& resume,
              const WallCrossings& walls)
        // Then four running sums of the boundaries' point balance, and for
        // each wall those of the fluid points that crossed into it (a leak)
        // and that /fluid/no_penetration held back (walls/wall_crossings.hpp).
        : out_(file,
               "time,step,fluid_points,wall_points,ghost_points,rigid_points,total_mass,kinetic_"
               "energy,max_density_deviation,mean_density_deviation,ghosts_spawned,points_in,"
               "points_out,ghosts_removed" +
                   crossing_columns(walls),
               resume) {}
    void write(const Simulation& s) {
        const auto& p = s.particles();
        const PointLedger& l = s.point_ledger();
        std::ostringstream row;
        row << s.time() << ',' << s.steps() << ',' << p.count(Kind::Fluid) << ','
            << p.count(Kind::Wall) << ',' << p.count(Kind::Ghost) << ',' << p.count(Kind::Rigid)
            << ',' << s.total_mass() << ',' << s.kinetic_energy() << ','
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

Json to_json(const PointLedger& l) {
    return {{"spawned", l.spawned},
            {"to_fluid", l.to_fluid},
            {"to_ghost", l.to_ghost},
            {"removed", l.removed}};
}

PointLedger ledger_from(const Json& j) {
    return PointLedger{j.at("spawned"), j.at("to_fluid"), j.at("to_ghost"), j.at("removed")};
}

// What a rolling checkpoint says of the run's outputs when it was written:
// each series file's length, the frames, and where the run began.
struct RunRecord {
    SeriesLengths series;
    std::vector<VtkSeries::Entry> frames;
    std::size_t fluid_at_start = 0;
    PointLedger ledger_at_start;
};

RunRecord read_run_record(const Json& run, const fs::path& checkpoint) {
    try {
        return RunRecord{run.at("series").get<SeriesLengths>(),
                         run.at("frames").get<std::vector<VtkSeries::Entry>>(),
                         run.at("start").at("fluid").get<std::size_t>(),
                         ledger_from(run.at("start").at("ledger"))};
    } catch (const std::exception& e) {
        throw InputError("checkpoint " + checkpoint.string() +
                         ": expected a run record (the series files' lengths, the frames and "
                         "where the run began), found " +
                         run.dump() + " (" + e.what() + ")");
    }
}

}  // namespace

RunResult run_scene(LoadedScene& scene, const RunOptions& options) {
    RunResult result;
    const std::string name = scene.resolved["name"].get<std::string>();
    result.folder = options.out.empty() ? fs::path("runs") / name : options.out;

    // Everything that can refuse the scene comes before anything is written:
    // the simulation (plugins, points), the state it starts from and the
    // stability guard. A refused scene leaves no run folder behind (and an
    // existing one as it was).
    Simulation simulation(scene);
    // A resumed run's record of its outputs at the checkpoint (rolling checkpoints carry one).
    std::optional<RunRecord> record;
    std::optional<SeriesLengths> resume_lengths;
    fs::path resumed_from;
    std::vector<std::string> skipped_checkpoints;
    if (options.resume) {
        run_folder::ResumePoint point = run_folder::newest_resume_point(result.folder);
        skipped_checkpoints = point.skipped;
        resumed_from = point.checkpoint.file;
        simulation.restore_checkpoint(point.contents, resumed_from.string(),
                                      Simulation::Restored::continued);
        record = read_run_record(point.contents.header["run"], resumed_from);
        resume_lengths = record->series;
    } else if (!options.from.empty()) {
        simulation.restore_checkpoint(read_checkpoint_file(options.from), options.from.string());
    }
    std::optional<std::string> step_warning;
    std::string step_note;
    if (simulation.fluid()) {
        const auto limits = simulation.step_limits();
        const double limit = std::min(limits.acoustic, limits.force);
        if (simulation.time_step() > limit) {
            std::ostringstream m;
            m << "/time/step " << simulation.time_step() << " s exceeds the stability limit "
              << limit << " s (" << limits.text << ")";
            if (options.strict)
                throw InputError(m.str() + "; refused because of --strict");
            step_warning = m.str();
        } else {
            std::ostringstream m;
            m << "time step " << simulation.time_step() << " s within the limits: " << limits.text;
            step_note = m.str();
        }
    }

    std::error_code ec;
    fs::create_directories(result.folder, ec);
    if (ec)
        throw InputError("cannot create run folder " + result.folder.string() + ": " +
                         ec.message());

    // A new run into a folder that held another: the old summary and rolling
    // checkpoints would say that this run finished, or be resumed in its place.
    if (!options.resume) {
        fs::remove(result.folder / run_folder::summary, ec);
        run_folder::remove_rolling_checkpoints(result.folder);
        run_folder::remove_unfinished_writes(result.folder);
    }
    // What the run used, before anything else can fail: a figure from this
    // folder can always be reproduced with `swell run scene.resolved.json`.
    // A resumed run was loaded from that file and leaves it as it is.
    if (!options.resume)
        write_file_atomically(result.folder / run_folder::resolved_scene,
                              scene.resolved.dump(2) + "\n", Sync::to_disk);
    // A resumed run appends to the log of the run it continues; --quiet
    // leaves the console warnings and errors only (log.txt has everything).
    auto log =
        make_run_log("run", result.folder / run_folder::log, "", options.resume, options.quiet);
    log->info("swell {} {} scene '{}' from {} into {}", SWELL_SDK_VERSION_STRING,
              options.resume ? "resuming" : "running", name, scene.source.file,
              result.folder.string());
    for (const auto& warning : scene.warnings)
        log->warn("{}", warning);
    if (options.resume) {
        for (const auto& why : skipped_checkpoints)
            log->warn("skipped a rolling checkpoint: {}", why);
        // Whatever the interrupted run did after this checkpoint is done again.
        run_folder::remove_rolling_checkpoints_after(result.folder, simulation.steps());
        run_folder::remove_unfinished_writes(result.folder);
        log->info("resuming from rolling checkpoint {} at step {}, t = {} s", resumed_from.string(),
                  simulation.steps(), simulation.time());
    } else if (!options.from.empty()) {
        log->info("continuing from checkpoint {} at step {}, t = {} s", options.from.string(),
                  simulation.steps(), simulation.time());
    }
    const auto& p = simulation.particles();
    log->info("{}D, {} points: {} fluid, {} wall, {} rigid, {} ghost; fields: {}", p.dimension(),
              p.size(), p.count(Kind::Fluid), p.count(Kind::Wall), p.count(Kind::Rigid),
              p.count(Kind::Ghost), [&] {
                  std::string f;
                  for (const auto& n : p.field_names())
                      f += (f.empty() ? "" : ", ") + n;
                  return f;
              }());
    std::string phases;
    for (const auto& ph : simulation.phases())
        phases += (phases.empty() ? "" : " -> ") + ph;
    log->info("phases per step: {}", phases.empty() ? std::string("(none)") : phases);
    for (const auto& lib : scene.registry->loaded_libraries())
        log->info("plugin library {} {} ({})", lib.name, lib.version, lib.file.string());

    for (const auto& b : simulation.bodies()) {
        const auto& st = b.state;
        log->info(
            "body '{}': mass {:.6g} kg, centre of mass ({:.6g}, {:.6g}, {:.6g}), principal inertia "
            "({:.6g}, {:.6g}, {:.6g}) kg m^2{}",
            b.name, st.mass, st.position[0], st.position[1], st.position[2],
            st.principal_inertia[0], st.principal_inertia[1], st.principal_inertia[2],
            b.hold_until > 0 ? fmt::format(", held until t = {} s", b.hold_until) : std::string());
    }
    if (step_warning)
        log->warn("{}", *step_warning);
    else if (!step_note.empty())
        log->info("{}", step_note);

    const Json& output = scene.resolved["output"];
    const double frame_every = output["every"].get<double>();
    const bool vtk = output["vtk"].get<bool>();
    const long long checkpoint_every_steps = output["checkpoint_every_steps"].get<long long>();
    const double checkpoint_every_seconds = output["checkpoint_every_seconds"].get<double>();

    const std::int64_t step_at_start = simulation.steps();  // of this process: not 0 after --from
    double point_steps = 0;  // points advanced, summed over this run's steps (the count changes)
    // Where the run began, for the summary's point balance: here, or for a
    // resumed run where the run it continues began.
    const std::size_t fluid_at_start =
        record ? record->fluid_at_start : simulation.particles().count(Kind::Fluid);
    const PointLedger ledger_at_start =
        record ? record->ledger_at_start : simulation.point_ledger();  // not zero after --from

    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };

    std::string failure;
    int interrupted_by = 0;
    std::size_t frame_count = 0;
    fs::path last_rolling;
    {
        // The writers live in this block: leaving it closes every series file
        // before the summary says whether they are complete.
        VtkSeries frames(result.folder);
        SeriesCsv series(result.folder / "series.csv", resume_lengths, simulation.wall_crossings());
        Probes probes(scene.resolved["probes"], result.folder / "probes.csv", simulation,
                      resume_lengths);
        BodySeries body_series(simulation, result.folder,
                               scene.resolved["probes"]["every"].get<double>(), resume_lengths);
        Progress progress(simulation.time(), simulation.steps(), simulation.end_time(),
                          output["progress_seconds"].get<double>(), options.quiet);

        // Frames at t = 0, every `frame_every` of simulated time, and at the end.
        double next_frame = 0;
        long long last_written_step = -1;
        if (record) {
            // The checkpoint's step was written (or not due) before the checkpoint.
            frames.resume(record->frames);
            last_written_step = simulation.steps();
            next_frame = next_sample_time(frame_every, simulation.time(), 1e-9 * frame_every);
        }
        auto write_outputs = [&](bool force) {
            const bool due =
                frame_every > 0 && simulation.time() + 1e-9 * frame_every >= next_frame;
            if (!(force || due) || last_written_step == simulation.steps())
                return;
            if (vtk)
                frames.write_frame(simulation.particles(), simulation.time());
            series.write(simulation);
            last_written_step = simulation.steps();
            if (frame_every > 0)
                while (next_frame <= simulation.time() + 1e-9 * frame_every)
                    next_frame += frame_every;
        };

        // Checkpoints at the scene's times (the first step that reaches each), and at the end.
        std::vector<double> checkpoint_times =
            output["checkpoint_times"].get<std::vector<double>>();
        std::sort(checkpoint_times.begin(), checkpoint_times.end());
        const double slack = 1e-9 * simulation.time_step();
        std::size_t next_checkpoint = 0;
        // After --from, a time the state is at is saved again; a resumed run saved it already.
        while (next_checkpoint < checkpoint_times.size() &&
               (options.resume ? checkpoint_times[next_checkpoint] - slack <= simulation.time()
                               : checkpoint_times[next_checkpoint] < simulation.time() - slack))
            ++next_checkpoint;
        auto save_checkpoints = [&] {
            while (next_checkpoint < checkpoint_times.size() &&
                   simulation.time() >= checkpoint_times[next_checkpoint] - slack) {
                const fs::path file =
                    result.folder /
                    ("checkpoint_t" + Json(checkpoint_times[next_checkpoint]).dump() +
                     ".checkpoint");
                simulation.write_checkpoint(file, scene.resolved);
                log->info("checkpoint at step {}, t = {} s: {}", simulation.steps(),
                          simulation.time(), file.string());
                ++next_checkpoint;
            }
        };

        // Rolling checkpoints: the state after this step's outputs, with where
        // each output stood, so that a resume cuts them back to exactly here.
        std::int64_t last_rolling_step = simulation.steps();  // nothing new to save yet
        double last_rolling_seconds = 0;
        auto write_rolling = [&] {
            SeriesLengths lengths;
            series.record(lengths);
            probes.record(lengths);
            body_series.record(lengths);
            const Json run = {
                {"series", lengths},
                {"frames", frames.entries()},
                {"start", {{"fluid", fluid_at_start}, {"ledger", to_json(ledger_at_start)}}}};
            last_rolling = run_folder::rolling_checkpoint(result.folder, simulation.steps());
            simulation.write_checkpoint(last_rolling, scene.resolved, run);
            // Only now that the new one is whole may the older ones go.
            run_folder::keep_newest_rolling_checkpoints(result.folder, 2);
            last_rolling_step = simulation.steps();
            last_rolling_seconds = elapsed();
        };
        auto rolling_due = [&] {
            if (simulation.steps() == last_rolling_step)
                return false;
            if (checkpoint_every_steps > 0 && simulation.steps() % checkpoint_every_steps == 0)
                return true;
            return checkpoint_every_seconds > 0 &&
                   elapsed() - last_rolling_seconds >= checkpoint_every_seconds;
        };

        try {
            if (!options.resume) {  // a resumed run's first step is the checkpoint's next
                save_checkpoints();
                write_outputs(true);
                probes.sample(simulation, true);
                body_series.write(simulation, true);
            }
            while (!simulation.finished()) {
                // Asked between steps, so the state stopped at is a whole step's.
                if ((interrupted_by = interrupt_signal()) != 0)
                    break;
                point_steps += static_cast<double>(simulation.particles().size());
                simulation.step();
                save_checkpoints();
                write_outputs(false);
                probes.sample(simulation);
                body_series.write(simulation);
                progress.update(simulation.time(), simulation.steps());
                // None at the last step: the end's forced rows come after it, and
                // a run that reached its end is finished (final.checkpoint).
                if (!simulation.finished() && rolling_due())
                    write_rolling();
            }
            if (interrupted_by != 0) {
                if (last_rolling_step != simulation.steps() || last_rolling.empty())
                    write_rolling();
                progress.finish(simulation.time(), simulation.steps());
                log->warn(
                    "interrupted by {} at step {}, t = {} s: state saved in {}; continue with "
                    "'swell run --resume {}'",
                    signal_name(interrupted_by), simulation.steps(), simulation.time(),
                    last_rolling.string(), result.folder.string());
            } else {
                write_outputs(true);
                probes.sample(simulation, true);
                body_series.write(simulation, true);
                progress.finish(simulation.time(), simulation.steps());
                if (output["final_checkpoint"].get<bool>())
                    simulation.write_checkpoint(result.folder / "final.checkpoint", scene.resolved);
            }
        } catch (const RunError& e) {
            progress.finish(simulation.time(), simulation.steps());
            failure = e.what();
            // The command line prints the failure as its last line; the log file keeps it too.
            log->sinks().front()->set_level(spdlog::level::off);
            log->error("{}", failure);
            if (vtk)  // the state that failed
                frames.write_frame(simulation.particles(), simulation.time());
        }
        frame_count = frames.frames();
    }

    result.steps = simulation.steps() - step_at_start;
    result.wall_seconds = elapsed();
    result.interrupted_by = failure.empty() ? interrupted_by : 0;
    Json summary;
    summary["scene"] = name;
    summary["status"] = !failure.empty() ? "failed" : interrupted_by ? "interrupted" : "finished";
    if (!failure.empty())
        summary["error"] = failure;
    if (result.interrupted_by != 0) {
        summary["interrupted_by"] = signal_name(interrupted_by);
        summary["checkpoint"] = last_rolling.filename().string();
        result.checkpoint = last_rolling;
    }
    summary["steps"] = result.steps;
    if (options.resume) {
        // The file's name: a finished run removes its rolling checkpoints.
        summary["resumed_from"] = resumed_from.filename().string();
        summary["step_at_start"] = step_at_start;
    } else if (!options.from.empty()) {  // the state came from there: keep it with the figures
        summary["from_checkpoint"] = fs::absolute(options.from).string();
        summary["step_at_start"] = step_at_start;
    }
    summary["simulated_time"] = simulation.time();
    summary["wall_seconds"] = result.wall_seconds;
    summary["points"] = simulation.particles().size();
    summary["particle_steps_per_second"] =
        result.wall_seconds > 0 ? point_steps / result.wall_seconds : 0.0;
    // Neighbour pairs within the support, summed over the points with sums (fluid,
    // and walls and rigid points where their sums are read), per second of the run.
    const double interactions = static_cast<double>(simulation.interactions());
    summary["interactions_per_second"] =
        result.wall_seconds > 0 ? interactions / result.wall_seconds : 0.0;
    summary["neighbours_per_point_step"] = point_steps > 0 ? interactions / point_steps : 0.0;
    summary["max_density_deviation"] = simulation.max_density_deviation();
    summary["frames"] = frame_count;
    for (const RigidBody& b : simulation.bodies()) {
        summary["bodies"][b.name] = {
            {"mass", b.state.mass},
            {"position", {b.state.position[0], b.state.position[1], b.state.position[2]}},
            {"unconverged_steps", b.unconverged_steps}};
        // This run's controlled steps: the sums start at 0 after --from, go on after --resume.
        if (b.tracking_steps > 0) {
            const double mean = b.tracking_error_sum / static_cast<double>(b.tracking_steps);
            summary["bodies"][b.name]["mean_abs_tracking_error"] = mean;
            summary["bodies"][b.name]["controlled_steps"] = b.tracking_steps;
            log->info("body '{}': mean |tracking error| {:.6g} over {} controlled steps", b.name,
                      mean, b.tracking_steps);
        }
        if (b.unconverged_steps > 0)
            log->warn(
                "body '{}': the integrator did not converge in {} steps (see its iterations "
                "column)",
                b.name, b.unconverged_steps);
    }
    {
        // The fluid count changes only by what the boundaries say they did (the
        // core checks every call); this is the run's balance, for the record.
        PointLedger l = simulation.point_ledger();
        l -= ledger_at_start;
        const long long fluid_now =
            static_cast<long long>(simulation.particles().count(Kind::Fluid));
        const bool closes =
            static_cast<long long>(fluid_at_start) + l.to_fluid - l.to_ghost == fluid_now;
        summary["point_balance"] = {{"fluid_at_start", fluid_at_start},
                                    {"fluid_at_end", fluid_now},
                                    {"in", l.to_fluid},
                                    {"out", l.to_ghost},
                                    {"ghosts_spawned", l.spawned},
                                    {"ghosts_removed", l.removed},
                                    {"ghosts_at_end", simulation.particles().count(Kind::Ghost)},
                                    {"closes", closes}};
        if (l.spawned + l.to_fluid + l.to_ghost + l.removed > 0)
            log->info(
                "point balance: {} fluid at the start + {} in - {} out = {} ({}); ghosts: {} "
                "spawned, {} removed, {} now",
                fluid_at_start, l.to_fluid, l.to_ghost, fluid_now,
                closes ? "closes" : "DOES NOT CLOSE", l.spawned, l.removed,
                simulation.particles().count(Kind::Ghost));
    }
    {
        // Fluid points that crossed into a wall: zero for a wall that holds;
        // and those /fluid/no_penetration held back: few where the walls' pressure holds.
        const WallCrossings& walls = simulation.wall_crossings();
        Json crossed = {{"total", walls.total_crossed()}},
             held = {{"total", walls.total_held_back()}};
        for (std::size_t k = 0; k < walls.names().size(); ++k) {
            crossed[walls.names()[k]] = walls.crossed()[k];
            held[walls.names()[k]] = walls.held_back()[k];
        }
        summary["wall_crossings"] = crossed;
        summary["wall_held_back"] = held;
        if (walls.total_crossed() > 0)
            log->warn(
                "{} fluid points crossed into walls ({}): the walls leak (see "
                "/fluid/no_penetration)",
                walls.total_crossed(), crossed.dump());
        if (walls.total_held_back() > 0)
            log->info(
                "no_penetration held back {} fluid points ({}); {} per 1000 point-steps",
                walls.total_held_back(), held.dump(),
                1000.0 * static_cast<double>(walls.total_held_back()) / std::max(1.0, point_steps));
    }
    Json phase_seconds = Json::object();
    for (const auto& [phase, seconds] : simulation.clock().seconds())
        phase_seconds[phase] = seconds;
    summary["phase_seconds"] = phase_seconds;
    write_file_atomically(result.folder / run_folder::summary, summary.dump(2) + "\n",
                          Sync::to_disk);
    // A finished run is not resumed: its end state is final.checkpoint.
    if (failure.empty() && result.interrupted_by == 0)
        run_folder::remove_rolling_checkpoints(result.folder);
    log->info("{} steps in {:.2f} s ({:.3g} particle-steps/s); results in {}", result.steps,
              result.wall_seconds, summary["particle_steps_per_second"].get<double>(),
              result.folder.string());
    if (!failure.empty())
        throw RunError(failure);
    return result;
}

}  // namespace swell
