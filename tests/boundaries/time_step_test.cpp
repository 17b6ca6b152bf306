// The CFL time step (/time/step_rule "cfl", DualSPHysics's rule): the value it
// takes from a state, the leapfrog's kick when the step changes, and the
// ceiling and end it keeps to.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fluid/fluid_fields.hpp"
#include "fluid/leapfrog.hpp"
#include "run/runner.hpp"
#include "scene/scene_loader.hpp"
#include "simulation/simulation.hpp"
#include "support/scratch_folder.hpp"
#include "swell/particle_store.hpp"

namespace {
swell::LoadedScene dam_break(std::vector<swell::SetOverride> overrides) {
    overrides.push_back({"/output/vtk", false});
    return swell::load_scene(SWELL_SOURCE_DIR "/scenes/dam_break/dam_break_2d.json", overrides);
}
}  // namespace

// From rest (u = 0 everywhere, so no pair separates), the rule is
// cfl min(sqrt(h / |a|max), h / c0), with |a|max over the fluid points of the
// accelerations the step's forces pass left in the store.
TEST(CflTimeStep, FromRestIsTheForceOrTheSoundLimit) {
    auto scene = dam_break({{"/time/step_rule", "cfl"}, {"/time/cfl", 0.3}, {"/time/step", 0.1}});
    swell::Simulation s(scene);
    s.step();
    const swell::ParticleStore& p = s.particles();
    const auto a = p.vector(swell::field::acceleration);
    double a_max = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind()[i] == swell::Kind::Fluid)
            a_max = std::max(a_max, std::hypot(a.c[0][i], a.c[1][i]));
    const double h = scene.resolved["fluid"]["spacing"].get<double>() *
                     scene.resolved["fluid"]["smoothing_ratio"].get<double>();
    const double c0 = scene.resolved["fluid"]["eos"]["c"].get<double>();
    ASSERT_GT(a_max, 9.81 * 0.5);
    const double expected = 0.3 * std::min(std::sqrt(h / a_max), h / c0);
    EXPECT_NEAR(s.time_step(), expected, 1e-12 * expected);
    EXPECT_EQ(s.time(), s.time_step());
}

// The ceiling is /time/step, and the last step is cut to end at /time/end.
TEST(CflTimeStep, KeepsToTheCeilingAndEndsAtTheEnd) {
    auto scene =
        dam_break({{"/time/step_rule", "cfl"}, {"/time/step", 2e-5}, {"/time/end", 0.00051}});
    swell::Simulation s(scene);
    std::vector<double> steps;
    while (!s.finished()) {
        s.step();
        steps.push_back(s.time_step());
    }
    ASSERT_EQ(steps.size(), 26u);  // 25 steps of 2e-5 s, then 1e-5 s to the end
    for (std::size_t k = 0; k + 1 < steps.size(); ++k)
        EXPECT_EQ(steps[k], 2e-5) << "step " << k;
    EXPECT_NEAR(steps.back(), 1e-5, 1e-15);
    EXPECT_NEAR(s.time(), 0.00051, 1e-15);
}

// The fluid's leapfrog with a step that changes: u(t + tau/2) = u(t - tau'/2)
// + a (tau' + tau)/2 moves a point under a constant acceleration exactly
// along its parabola; the kick by tau alone (the fixed step's) leaves it.
TEST(CflTimeStep, TheKickFollowsAParabolaWhateverTheSteps) {
    const std::vector<double> steps = {1e-3, 3e-3, 0.5e-3, 2e-3, 2e-3, 0.7e-3, 4e-3, 1e-3};
    auto run = [&](bool with_previous_step) {
        swell::ParticleStore p(2);
        for (const char* f : {swell::field::position, swell::field::velocity,
                              swell::field::velocity_half, swell::field::acceleration})
            p.declare_vector(f);
        p.declare_scalar(swell::field::density, 1000);
        p.declare_scalar(swell::field::density_rate);
        p.add_points(1, swell::Kind::Fluid);
        p.vector(swell::field::velocity).c[0][0] = 1.0;
        p.vector(swell::field::acceleration).c[1][0] = -9.81;
        double t = 0;
        for (std::size_t k = 0; k < steps.size(); ++k) {
            const double previous = k > 0 && with_previous_step ? steps[k - 1] : steps[k];
            swell::kick(p, previous, steps[k], k == 0);
            swell::drift(p, steps[k]);
            t += steps[k];
        }
        const auto x = p.vector(swell::field::position);
        return std::hypot(x.c[0][0] - t, x.c[1][0] + 0.5 * 9.81 * t * t);
    };
    EXPECT_LT(run(true), 1e-15);
    EXPECT_GT(run(false), 1e-6);
}

// A run's series.csv records each frame's step, so that a CFL run's steps can
// be read from its folder: the column changes from frame to frame, stays
// under the ceiling, and a fixed run's is its /time/step.
TEST(CflTimeStep, TheRunsSeriesRecordsTheStep) {
    auto steps_in = [](const std::string& name, std::vector<swell::SetOverride> overrides) {
        overrides.push_back({"/time/end", 0.02});
        overrides.push_back({"/output/every", 0.002});
        auto scene = dam_break(overrides);
        swell::RunOptions options;
        options.out = swell_test::scratch_folder() / name;
        options.quiet = true;
        swell::run_scene(scene, options);
        std::ifstream in(options.out / "series.csv");
        std::string line;
        std::getline(in, line);
        EXPECT_EQ(line.rfind("time,step,time_step,", 0), 0u) << line;
        std::vector<double> steps;
        while (std::getline(in, line)) {
            std::istringstream row(line);
            std::string time, step, time_step;
            std::getline(row, time, ',');
            std::getline(row, step, ',');
            std::getline(row, time_step, ',');
            if (step != "0")
                steps.push_back(std::stod(time_step));
        }
        return steps;
    };
    const std::vector<double> cfl =
        steps_in("series_cfl", {{"/time/step_rule", "cfl"}, {"/time/step", 1e-4}});
    ASSERT_GE(cfl.size(), 5u);
    EXPECT_NE(*std::min_element(cfl.begin(), cfl.end()), *std::max_element(cfl.begin(), cfl.end()));
    EXPECT_LT(*std::max_element(cfl.begin(), cfl.end()), 1e-4);
    for (double s : steps_in("series_fixed", {}))
        EXPECT_EQ(s, 4e-5);
}
