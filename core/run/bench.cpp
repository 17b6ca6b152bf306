#include "run/bench.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "fluid/fluid_fields.hpp"
#include "simulation/checkpoint_file.hpp"
#include "simulation/simulation.hpp"

namespace swell {

namespace {
// Where each point stood when a list with each skin was last built, by id
// (the store is sorted and points come and go), and how often it was rebuilt.
class SkinWatch {
  public:
    explicit SkinWatch(const Simulation& s) : h_(s.fluid() ? s.fluid()->h : 0.0) {
        const double h = h_;
        const double radius = s.fluid() ? s.fluid()->table.radius() : 0.0;
        for (double skin : {0.1, 0.2, 0.5}) {
            SkinReport r;
            r.skin_over_h = skin;
            r.pairs_factor = radius > 0
                                 ? std::pow((radius + skin * h) / radius, s.particles().dimension())
                                 : 0.0;
            reports_.push_back(r);
        }
        reference_.resize(reports_.size());
        for (std::size_t k = 0; k < reports_.size(); ++k)
            rebuild(s, k);
    }

    void after_step(const Simulation& s) {
        for (std::size_t k = 0; k < reports_.size(); ++k)
            if (largest_move(s, k) > 0.5 * reports_[k].skin_over_h * h_) {
                ++reports_[k].rebuilds;
                rebuild(s, k);
            }
    }
    const std::vector<SkinReport>& reports() const { return reports_; }

  private:
    using Positions = std::vector<std::array<double, 3>>;
    static bool moves(Kind k) { return k == Kind::Fluid || k == Kind::Ghost || k == Kind::Rigid; }

    void rebuild(const Simulation& s, std::size_t k) {
        const ParticleStore& p = s.particles();
        Positions& ref = reference_[k];
        ref.assign(p.next_id(), {NAN, NAN, NAN});
        const ConstVectorColumns x = p.vector(field::position);
        for (std::size_t i = 0; i < p.size(); ++i)
            for (int d = 0; d < p.dimension(); ++d)
                ref[p.id()[i]][d] = x.c[d][i];
    }

    // The largest distance a point has moved since the build (minimum image
    // on periodic axes); a point added since then is taken from where it is.
    double largest_move(const Simulation& s, std::size_t k) {
        const ParticleStore& p = s.particles();
        const Domain& domain = s.domain();
        Positions& ref = reference_[k];
        if (ref.size() < p.next_id())
            ref.resize(p.next_id(), {NAN, NAN, NAN});
        const ConstVectorColumns x = p.vector(field::position);
        double largest = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (!moves(p.kind()[i]))
                continue;
            std::array<double, 3>& r = ref[p.id()[i]];
            double d2 = 0;
            for (int d = 0; d < p.dimension(); ++d) {
                if (std::isnan(r[d]))
                    r[d] = x.c[d][i];
                double dx = x.c[d][i] - r[d];
                if (domain.periodic[d]) {
                    const double period = domain.max[d] - domain.min[d];
                    dx -= period * std::round(dx / period);
                }
                d2 += dx * dx;
            }
            largest = std::max(largest, d2);
        }
        return std::sqrt(largest);
    }

    double h_;
    std::vector<SkinReport> reports_;
    std::vector<Positions> reference_;
};
}  // namespace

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
    const double time_before = simulation.time();
    std::optional<SkinWatch> skins;
    if (options.skins)
        skins.emplace(simulation);
    std::int64_t store_changes = 0;
    double wall = 0;
    for (std::int64_t k = 0; k < options.steps; ++k) {
        point_steps += static_cast<double>(simulation.particles().size());
        const PointLedger before = simulation.point_ledger();
        const auto start = std::chrono::steady_clock::now();
        simulation.step();
        wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const PointLedger& after = simulation.point_ledger();
        if (after.spawned != before.spawned || after.removed != before.removed)
            ++store_changes;
        if (skins)  // outside the timed step
            skins->after_step(simulation);
    }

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
    r.simulated_seconds = simulation.time() - time_before;
    r.mean_time_step =
        options.steps > 0 ? r.simulated_seconds / static_cast<double>(options.steps) : 0.0;
    r.wall_seconds_per_simulated_second =
        r.simulated_seconds > 0 ? wall / r.simulated_seconds : 0.0;
    r.steps_with_store_changes = store_changes;
    if (skins)
        r.skins = skins->reports();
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
    add("simulated time            %.6g s (mean step %.4g s, %.4g wall s per simulated s)\n",
        r.simulated_seconds, r.mean_time_step, r.wall_seconds_per_simulated_second);
    for (const SkinReport& k : r.skins)
        add("skin %.1f h                rebuilt %lld times in %lld steps for movement alone "
            "(%.3g times the pairs)\n",
            k.skin_over_h, static_cast<long long>(k.rebuilds), static_cast<long long>(r.steps),
            k.pairs_factor);
    add("steps that add or remove points %lld of %lld\n",
        static_cast<long long>(r.steps_with_store_changes), static_cast<long long>(r.steps));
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
    Json skins = Json::array();
    for (const SkinReport& k : r.skins)
        skins.push_back({{"skin_over_h", k.skin_over_h},
                         {"rebuilds", k.rebuilds},
                         {"pairs_factor", k.pairs_factor}});
    return Json{{"scene", r.scene},
                {"precision", r.precision},
                {"threads", r.threads},
                {"mean_points", r.mean_points},
                {"steps", r.steps},
                {"wall_seconds", r.wall_seconds},
                {"particle_steps_per_second", r.particle_steps_per_second},
                {"interactions_per_second", r.interactions_per_second},
                {"neighbours_per_point", r.neighbours_per_point},
                {"simulated_seconds", r.simulated_seconds},
                {"mean_time_step", r.mean_time_step},
                {"wall_seconds_per_simulated_second", r.wall_seconds_per_simulated_second},
                {"phase_seconds", r.phase_seconds},
                {"steps_with_store_changes", r.steps_with_store_changes},
                {"skins", skins}};
}

}  // namespace swell
