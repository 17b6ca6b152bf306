// run_scene, in the order a run goes: refuse what cannot run before anything
// is written, prepare the folder, say what will run, run the time loop with
// its outputs, then write the summary.
#include "run/runner.hpp"

#include <spdlog/sinks/sink.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "errors.hpp"
#include "output/atomic_file.hpp"
#include "output/run_log.hpp"
#include "output/vtk_writer.hpp"
#include "run/interruption.hpp"
#include "run/probes.hpp"
#include "run/run_folder.hpp"
#include "run/run_outputs.hpp"
#include "run/run_summary.hpp"
#include "run/threads.hpp"
#include "simulation/simulation.hpp"
#include "swell/version.hpp"

namespace swell {

namespace fs = std::filesystem;

namespace {

// The state the run starts from: t = 0, a checkpoint (--from), or the
// newest rolling checkpoint of an interrupted run (--resume), with that
// run's record of its outputs.
struct StartingPoint {
    std::optional<RunRecord> record;
    fs::path resumed_from;
    std::vector<std::string> skipped_checkpoints;
};

StartingPoint restore_starting_point(Simulation& simulation, const fs::path& folder,
                                     const RunOptions& options) {
    StartingPoint start;
    if (options.resume) {
        run_folder::ResumePoint point = run_folder::newest_resume_point(folder);
        start.skipped_checkpoints = point.skipped;
        start.resumed_from = point.checkpoint.file;
        simulation.restore_checkpoint(point.contents, start.resumed_from.string(),
                                      Simulation::Restored::continued);
        start.record = RunRecord::read(point.contents.header["run"], start.resumed_from);
    } else if (!options.from.empty()) {
        simulation.restore_checkpoint(read_checkpoint_file(options.from), options.from.string());
    }
    return start;
}

}  // namespace

TimeStepCheck check_time_step(const Simulation& simulation, bool strict,
                              const SceneSource& source) {
    TimeStepCheck check;
    if (!simulation.fluid())
        return check;
    const auto limits = simulation.step_limits();
    const double limit = std::min(limits.acoustic, limits.force);
    std::ostringstream m;
    if (simulation.adaptive_steps()) {
        m << "time step by the CFL rule (/time/step_rule \"cfl\"), at most "
          << simulation.scene_time_step() << " s; the limits now: " << limits.text;
        check.note = m.str();
    } else if (simulation.time_step() > limit) {
        m << simulation.time_step() << " s exceeds the stability limit " << limit << " s ("
          << limits.text << ")";
        if (strict)
            source.fail("/time/step", m.str() + "; refused because of --strict");
        check.warning = source.describe("/time/step", m.str());
    } else {
        m << "time step " << simulation.time_step() << " s within the limits: " << limits.text;
        check.note = m.str();
    }
    return check;
}

namespace {

// The run folder, made or cleaned, with the resolved scene in it.
void prepare_folder(const fs::path& folder, const LoadedScene& scene, const RunOptions& options) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
        throw InputError("cannot create run folder " + folder.string() + ": " + ec.message());
    if (options.resume)  // the resolved scene is the one the run was loaded from
        return;
    // A new run into a folder that held another: the old summary and rolling
    // checkpoints would say that this run finished, or be resumed in its place,
    // and the old frames would outnumber the new ones in frames/.
    fs::remove(folder / run_folder::summary, ec);
    run_folder::remove_rolling_checkpoints(folder);
    VtkSeries::remove_frames(folder);
    run_folder::remove_unfinished_writes(folder);
    // What the run used, before anything else can fail: a figure from this
    // folder can always be reproduced with `swell run scene.resolved.json`.
    write_file_atomically(folder / run_folder::resolved_scene, scene.resolved.dump(2) + "\n",
                          Sync::to_disk);
}

// The log's opening: what runs, from where, with which points, phases,
// plugins and bodies, and the time step's check.
void log_start(spdlog::logger& log, const LoadedScene& scene, const Simulation& simulation,
               const RunOptions& options, const fs::path& folder, const StartingPoint& start,
               const TimeStepCheck& step) {
    const std::string name = scene.resolved["name"].get<std::string>();
    log.info("swell {} {} scene '{}' from {} into {}", SWELL_SDK_VERSION_STRING,
             options.resume ? "resuming" : "running", name, scene.source.file, folder.string());
    for (const auto& warning : scene.warnings)
        log.warn("{}", warning);
    for (const auto& note : scene.notes)
        log.info("{}", note);
    if (options.resume) {
        for (const auto& why : start.skipped_checkpoints)
            log.warn("skipped a rolling checkpoint: {}", why);
        log.info("resuming from rolling checkpoint {} at step {}, t = {} s",
                 start.resumed_from.string(), simulation.steps(), simulation.time());
    } else if (!options.from.empty()) {
        log.info("continuing from checkpoint {} at step {}, t = {} s", options.from.string(),
                 simulation.steps(), simulation.time());
    }
    const auto& p = simulation.particles();
    std::string fields;
    for (const auto& n : p.field_names())
        fields += (fields.empty() ? "" : ", ") + n;
    log.info("{}D, {} points: {} fluid, {} wall, {} rigid, {} ghost; fields: {}", p.dimension(),
             p.size(), p.count(Kind::Fluid), p.count(Kind::Wall), p.count(Kind::Rigid),
             p.count(Kind::Ghost), fields);
    std::string phases;
    for (const auto& ph : simulation.phases())
        phases += (phases.empty() ? "" : " -> ") + ph;
    log.info("phases per step: {}", phases.empty() ? std::string("(none)") : phases);
    const char* policy = std::getenv("OMP_WAIT_POLICY");
    log.info("{} thread{} (OMP_WAIT_POLICY {})", thread_count(), thread_count() == 1 ? "" : "s",
             policy ? policy : "unset");
    for (const auto& lib : scene.registry->loaded_libraries())
        log.info("plugin library {} {} ({})", lib.name, lib.version, lib.file.string());
    for (const auto& b : simulation.bodies()) {
        const auto& st = b.state;
        log.info(
            "body '{}': mass {:.6g} kg, centre of mass ({:.6g}, {:.6g}, {:.6g}), principal inertia "
            "({:.6g}, {:.6g}, {:.6g}) kg m^2{}",
            b.name, st.mass, st.position[0], st.position[1], st.position[2],
            st.principal_inertia[0], st.principal_inertia[1], st.principal_inertia[2],
            b.hold_until > 0 ? fmt::format(", held until t = {} s", b.hold_until) : std::string());
    }
    if (step.warning)
        log.warn("{}", *step.warning);
    else if (!step.note.empty())
        log.info("{}", step.note);
}

// The time loop with its outputs, to the end, an interruption (asked
// between steps, so the state stopped at is a whole step's) or a failure.
void run_time_loop(Simulation& simulation, RunOutputs& outputs, const RunOptions& options,
                   const fs::path& folder, spdlog::logger& log, RunEnd& end) {
    try {
        if (!options.resume)  // a resumed run's first step is the checkpoint's next
            outputs.at_start();
        while (!simulation.finished()) {
            if ((end.interrupted_by = interrupt_signal()) != 0)
                break;
            end.point_steps += static_cast<double>(simulation.particles().size());
            simulation.step();
            outputs.after_step(simulation.finished());
        }
        if (end.interrupted_by != 0) {
            outputs.at_interruption();
            log.warn(
                "interrupted by {} at step {}, t = {} s: state saved in {}; continue with "
                "'swell run --resume {}'",
                signal_name(end.interrupted_by), simulation.steps(), simulation.time(),
                outputs.last_rolling_checkpoint().string(), folder.string());
        } else {
            outputs.at_end();
        }
    } catch (const RunError& e) {
        outputs.finish_progress();
        end.failure = e.what();
        // The command line prints the failure as its last line; the log file keeps it too.
        log.sinks().front()->set_level(spdlog::level::off);
        log.error("{}", end.failure);
        outputs.write_failed_state();
    }
    end.frames = outputs.frames();
    end.last_rolling = outputs.last_rolling_checkpoint();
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
    const StartingPoint start = restore_starting_point(simulation, result.folder, options);
    const TimeStepCheck step_check = check_time_step(simulation, options.strict, scene.source);
    Probes::check(scene.resolved["probes"], simulation, scene.source);

    prepare_folder(result.folder, scene, options);
    // A resumed run appends to the log of the run it continues; --quiet
    // leaves the console warnings and errors only (log.txt has everything).
    auto log =
        make_run_log("run", result.folder / run_folder::log, "", options.resume, options.quiet);
    if (options.resume) {
        // Whatever the interrupted run did after its checkpoint is done again.
        run_folder::remove_rolling_checkpoints_after(result.folder, simulation.steps());
        run_folder::remove_unfinished_writes(result.folder);
    }
    log_start(*log, scene, simulation, options, result.folder, start, step_check);

    RunEnd end;
    end.step_at_start = simulation.steps();
    // Where the run began, for the summary's point balance: here, or for a
    // resumed run where the run it continues began (not zero after --from).
    const RunStart run_start = start.record ? start.record->start
                                            : RunStart{simulation.particles().count(Kind::Fluid),
                                                       simulation.point_ledger()};
    const auto began = std::chrono::steady_clock::now();
    {
        // The outputs live in this block: leaving it closes every series
        // file before the summary says whether they are complete.
        RunOutputs outputs(result.folder, scene.resolved, simulation,
                           OutputSettings::from(scene.resolved), start.record, run_start, *log,
                           options.quiet);
        run_time_loop(simulation, outputs, options, result.folder, *log, end);
    }
    end.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

    const Json summary =
        run_summary(name, simulation, options, start.resumed_from, run_start, end, *log);
    write_file_atomically(result.folder / run_folder::summary, summary.dump(2) + "\n",
                          Sync::to_disk);
    // A finished run is not resumed: its end state is final.checkpoint.
    const bool finished = end.failure.empty() && end.interrupted_by == 0;
    if (finished)
        run_folder::remove_rolling_checkpoints(result.folder);
    log->info("{} steps in {:.2f} s ({:.3g} particle-steps/s); results in {}",
              summary["steps"].get<long long>(), end.wall_seconds,
              summary["particle_steps_per_second"].get<double>(), result.folder.string());
    if (!end.failure.empty())
        throw RunError(end.failure);
    result.steps = summary["steps"].get<long long>();
    result.wall_seconds = end.wall_seconds;
    result.interrupted_by = end.failure.empty() ? end.interrupted_by : 0;
    if (result.interrupted_by != 0)
        result.checkpoint = end.last_rolling;
    return result;
}

}  // namespace swell
