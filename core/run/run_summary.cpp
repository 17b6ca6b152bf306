#include "run/run_summary.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "run/interruption.hpp"

namespace swell {

namespace fs = std::filesystem;

namespace {

// Each body's mass, where it ended, and its controller's mean tracking error.
Json bodies_summary(const Simulation& simulation, spdlog::logger& log) {
    Json bodies = Json::object();
    for (const RigidBody& b : simulation.bodies()) {
        bodies[b.name] = {
            {"mass", b.state.mass},
            {"position", {b.state.position[0], b.state.position[1], b.state.position[2]}},
            {"unconverged_steps", b.unconverged_steps}};
        // This run's controlled steps: the sums start at 0 after --from, go on after --resume.
        if (b.tracking_steps > 0) {
            const double mean = b.tracking_error_sum / static_cast<double>(b.tracking_steps);
            bodies[b.name]["mean_abs_tracking_error"] = mean;
            bodies[b.name]["controlled_steps"] = b.tracking_steps;
            log.info("body '{}': mean |tracking error| {:.6g} over {} controlled steps", b.name,
                     mean, b.tracking_steps);
        }
        if (b.unconverged_steps > 0)
            log.warn(
                "body '{}': the integrator did not converge in {} steps (see its iterations "
                "column)",
                b.name, b.unconverged_steps);
    }
    return bodies;
}

// The fluid count changes only by what the boundaries say they did (the
// core checks every call); this is the run's balance, for the record.
Json point_balance(const Simulation& simulation, const RunStart& start, spdlog::logger& log) {
    PointLedger l = simulation.point_ledger();
    l -= start.ledger;
    const long long fluid_now = static_cast<long long>(simulation.particles().count(Kind::Fluid));
    const bool closes = static_cast<long long>(start.fluid) + l.to_fluid - l.to_ghost == fluid_now;
    if (l.spawned + l.to_fluid + l.to_ghost + l.removed > 0)
        log.info(
            "point balance: {} fluid at the start + {} in - {} out = {} ({}); ghosts: {} "
            "spawned, {} removed, {} now",
            start.fluid, l.to_fluid, l.to_ghost, fluid_now, closes ? "closes" : "DOES NOT CLOSE",
            l.spawned, l.removed, simulation.particles().count(Kind::Ghost));
    return {{"fluid_at_start", start.fluid},
            {"fluid_at_end", fluid_now},
            {"in", l.to_fluid},
            {"out", l.to_ghost},
            {"ghosts_spawned", l.spawned},
            {"ghosts_removed", l.removed},
            {"ghosts_at_end", simulation.particles().count(Kind::Ghost)},
            {"closes", closes}};
}

// Fluid points that crossed into a wall: zero for a wall that holds; and
// those /fluid/no_penetration held back: few where the walls' pressure holds.
void wall_summary(const Simulation& simulation, double point_steps, Json& summary,
                  spdlog::logger& log) {
    const WallCrossings& walls = simulation.wall_crossings();
    Json crossed = {{"total", walls.total_crossed()}}, held = {{"total", walls.total_held_back()}};
    for (std::size_t k = 0; k < walls.names().size(); ++k) {
        crossed[walls.names()[k]] = walls.crossed()[k];
        held[walls.names()[k]] = walls.held_back()[k];
    }
    summary["wall_crossings"] = crossed;
    summary["wall_held_back"] = held;
    if (walls.total_crossed() > 0)
        log.warn(
            "{} fluid points crossed into walls ({}): the walls leak (see /fluid/no_penetration)",
            walls.total_crossed(), crossed.dump());
    if (walls.total_held_back() > 0)
        log.info(
            "no_penetration held back {} fluid points ({}); {} per 1000 point-steps",
            walls.total_held_back(), held.dump(),
            1000.0 * static_cast<double>(walls.total_held_back()) / std::max(1.0, point_steps));
}

}  // namespace

Json run_summary(const std::string& scene_name, const Simulation& simulation,
                 const RunOptions& options, const fs::path& resumed_from, const RunStart& start,
                 const RunEnd& end, spdlog::logger& log) {
    Json summary;
    summary["scene"] = scene_name;
    summary["status"] = !end.failure.empty() ? "failed"
                        : end.interrupted_by ? "interrupted"
                                             : "finished";
    if (!end.failure.empty())
        summary["error"] = end.failure;
    if (end.failure.empty() && end.interrupted_by != 0) {
        summary["interrupted_by"] = signal_name(end.interrupted_by);
        summary["checkpoint"] = end.last_rolling.filename().string();
    }
    const long long steps = simulation.steps() - end.step_at_start;
    summary["steps"] = steps;
    if (options.resume) {
        // The file's name: a finished run removes its rolling checkpoints.
        summary["resumed_from"] = resumed_from.filename().string();
        summary["step_at_start"] = end.step_at_start;
    } else if (!options.from.empty()) {  // the state came from there: keep it with the figures
        summary["from_checkpoint"] = fs::absolute(options.from).string();
        summary["step_at_start"] = end.step_at_start;
    }
    summary["simulated_time"] = simulation.time();
    summary["wall_seconds"] = end.wall_seconds;
    summary["points"] = simulation.particles().size();
    summary["particle_steps_per_second"] =
        end.wall_seconds > 0 ? end.point_steps / end.wall_seconds : 0.0;
    // Neighbour pairs within the support, summed over the points with sums (fluid,
    // and walls and rigid points where their sums are read), per second of the run.
    const double interactions = static_cast<double>(simulation.interactions());
    summary["interactions_per_second"] =
        end.wall_seconds > 0 ? interactions / end.wall_seconds : 0.0;
    summary["neighbours_per_point_step"] =
        end.point_steps > 0 ? interactions / end.point_steps : 0.0;
    summary["max_density_deviation"] = simulation.max_density_deviation();
    summary["frames"] = end.frames;
    const Json bodies = bodies_summary(simulation, log);
    if (!bodies.empty())
        summary["bodies"] = bodies;
    summary["point_balance"] = point_balance(simulation, start, log);
    wall_summary(simulation, end.point_steps, summary, log);
    Json phase_seconds = Json::object();
    for (const auto& [phase, seconds] : simulation.clock().seconds())
        phase_seconds[phase] = seconds;
    summary["phase_seconds"] = phase_seconds;
    return summary;
}

}  // namespace swell
