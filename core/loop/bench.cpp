#include "loop/bench.hpp"

#include <chrono>
#include <cstdio>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "checkpoint/checkpoint_file.hpp"
#include "loop/simulation.hpp"

namespace swell {

BenchReport bench_scene(LoadedScene& scene, const BenchOptions& options) {
    Simulation simulation(scene);
    if (!options.from.empty())
        simulation.restore_checkpoint(read_checkpoint_file(options.from), options.from.string());
    // The scene's end time does not stop a benchmark: it runs the steps asked for.
    for (std::int64_t k = 0; k < options.warmup; ++k)
        simulation.step();

    const auto phases_before = simulation.clock().seconds();
    const std::uint64_t interactions_before = simulation.interactions();
    double point_steps = 0;
    const auto start = std::chrono::steady_clock::now();
    for (std::int64_t k = 0; k < options.steps; ++k) {
        point_steps += static_cast<double>(simulation.particles().size());
        simulation.step();
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    BenchReport r;
    r.scene = scene.resolved["name"].get<std::string>();
    if (scene.resolved.contains("fluid"))
        r.precision = scene.resolved["fluid"]["precision"].get<std::string>();
#ifdef _OPENMP
    r.threads = omp_get_max_threads();
#endif
    r.steps = options.steps;
    r.mean_points = options.steps > 0 ? point_steps / static_cast<double>(options.steps) : 0.0;
    r.wall_seconds = wall;
    const double interactions =
        static_cast<double>(simulation.interactions() - interactions_before);
    r.particle_steps_per_second = wall > 0 ? point_steps / wall : 0.0;
    r.interactions_per_second = wall > 0 ? interactions / wall : 0.0;
    r.neighbours_per_point = point_steps > 0 ? interactions / point_steps : 0.0;
    for (const auto& [phase, seconds] : simulation.clock().seconds()) {
        const auto before = phases_before.find(phase);
        r.phase_seconds[phase] = seconds - (before == phases_before.end() ? 0.0 : before->second);
    }
    return r;
}

std::string format_report(const BenchReport& r) {
    char line[256];
    std::string text;
    auto add = [&](const char* format, auto... values) {
        std::snprintf(line, sizeof line, format, values...);
        text += line;
    };
    add("scene                     %s\n", r.scene.c_str());
    if (!r.precision.empty())
        add("pair sums precision       %s\n", r.precision.c_str());
    add("threads                   %d\n", r.threads);
    add("points (mean)             %.0f\n", r.mean_points);
    add("steps                     %lld\n", static_cast<long long>(r.steps));
    add("wall time                 %.3f s (%.3f ms per step)\n", r.wall_seconds,
        r.steps > 0 ? 1e3 * r.wall_seconds / static_cast<double>(r.steps) : 0.0);
    add("particle-steps per second %.3e\n", r.particle_steps_per_second);
    add("interactions per second   %.3e (%.1f neighbours per point)\n", r.interactions_per_second,
        r.neighbours_per_point);
    text += "phases:\n";  // not add(): clang warns on a format with no arguments
    double timed = 0;
    for (const auto& [phase, seconds] : r.phase_seconds)
        timed += seconds;
    for (const auto& [phase, seconds] : r.phase_seconds)
        add("  %-24s %8.3f s %5.1f%%\n", phase.c_str(), seconds,
            r.wall_seconds > 0 ? 100 * seconds / r.wall_seconds : 0.0);
    add("  %-24s %8.3f s %5.1f%%\n", "(outside the phases)", r.wall_seconds - timed,
        r.wall_seconds > 0 ? 100 * (r.wall_seconds - timed) / r.wall_seconds : 0.0);
    return text;
}

Json report_json(const BenchReport& r) {
    return Json{{"scene", r.scene},
                {"precision", r.precision},
                {"threads", r.threads},
                {"mean_points", r.mean_points},
                {"steps", r.steps},
                {"wall_seconds", r.wall_seconds},
                {"particle_steps_per_second", r.particle_steps_per_second},
                {"interactions_per_second", r.interactions_per_second},
                {"neighbours_per_point", r.neighbours_per_point},
                {"phase_seconds", r.phase_seconds}};
}

}  // namespace swell
