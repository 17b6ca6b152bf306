// `swell bench`: how fast a scene runs, one number per question a user of an
// SPH code asks (points, particle-steps and neighbour interactions per second,
// where the time goes), over steps run without any output.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "scene/scene_loader.hpp"

namespace swell {

struct BenchOptions {
    std::int64_t steps = 50;     // steps measured
    std::int64_t warmup = 5;     // steps run first and not measured (buffers grow, caches fill)
    std::filesystem::path from;  // start from this checkpoint's state (empty: the scene's start)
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
    std::map<std::string, double> phase_seconds;
};

BenchReport bench_scene(LoadedScene& scene, const BenchOptions& options);

// A table for people, and a JSON object for scripts.
std::string format_report(const BenchReport& report);
Json report_json(const BenchReport& report);

}  // namespace swell
