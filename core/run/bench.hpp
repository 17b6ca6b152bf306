// `swell bench`: how fast a scene runs, one number per question a user of an
// SPH code asks (points, particle-steps and neighbour interactions per second,
// where the time goes), over steps run without any output.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "scene/scene_loader.hpp"

namespace swell {

struct BenchOptions {
    std::int64_t steps = 50;     // steps measured
    std::int64_t warmup = 5;     // steps run first and not measured (buffers grow, caches fill)
    std::filesystem::path from;  // start from this checkpoint's state (empty: the scene's start)
    bool skins = false;          // measure how often a list with a skin would be rebuilt
};

// A neighbour list kept over steps with a skin s (pairs within R + s, R the
// support) must be rebuilt once a point has moved s/2 since the last build,
// and whenever points are added or removed (indices change). Measured over
// the bench's steps, not estimated.
struct SkinReport {
    double skin_over_h = 0;
    std::int64_t rebuilds = 0;  // for movement alone, over the measured steps
    double pairs_factor = 0;    // ((R + s) / R)^dimension: the pairs such a list holds
};

struct BenchReport {
    std::string scene;
    std::string precision;  // of the pair sums (/fluid/precision); empty without a fluid
    int threads = 1;
    std::int64_t steps = 0;
    double mean_points = 0;  // points in the store, mean over the measured steps
    double wall_seconds = 0;
    double particle_steps_per_second = 0;
    double interactions_per_second = 0;  // neighbour pairs within the support, per second
    double neighbours_per_point = 0;     // interactions per particle-step
    // What the steps covered: with /time/step_rule "cfl" the step changes, and
    // what a user pays is wall time per simulated second, not per step.
    double simulated_seconds = 0;
    double mean_time_step = 0;
    double wall_seconds_per_simulated_second = 0;
    std::map<std::string, double> phase_seconds;
    std::vector<SkinReport> skins;              // with BenchOptions::skins
    std::int64_t steps_with_store_changes = 0;  // points spawned or removed in the step
};

BenchReport bench_scene(LoadedScene& scene, const BenchOptions& options);

// A table for people, and a JSON object for scripts.
std::string format_report(const BenchReport& report);
Json report_json(const BenchReport& report);

}  // namespace swell
