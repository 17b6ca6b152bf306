// Physics against exact answers and published data, on the project's own
// scenes at the resolutions their files give (or coarser, where said).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "fluid/fluid_fields.hpp"
#include "run/probes.hpp"
#include "scene/scene_loader.hpp"
#include "simulation/simulation.hpp"

namespace {

using swell::Kind;

const std::string scenes = SWELL_SOURCE_DIR "/scenes/";

swell::LoadedScene load(const std::string& file, const std::vector<std::string>& sets = {}) {
    std::vector<swell::SetOverride> overrides;
    for (const auto& s : sets)
        overrides.push_back(swell::parse_set_override(s));
    return swell::load_scene(scenes + file, overrides);
}

// Steps to the scene's end, calling observe() after every step.
void run(swell::Simulation& simulation,
         const std::function<void(const swell::Simulation&)>& observe) {
    while (!simulation.finished()) {
        simulation.step();
        observe(simulation);
    }
}

// Martin & Moyce (1952), n^2 = 2: (T, Z) rows.
std::vector<std::pair<double, double>> surge_front_data() {
    std::ifstream in(SWELL_SOURCE_DIR "/tests/data/martin_moyce_1952_surge_front.csv");
    std::vector<std::pair<double, double>> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line[0] == 'T')
            continue;
        std::istringstream s(line);
        double t, z;
        char comma;
        s >> t >> comma >> z;
        rows.emplace_back(t, z);
    }
    return rows;
}

double interpolate(const std::vector<std::pair<double, double>>& series, double x) {
    for (std::size_t k = 1; k < series.size(); ++k)
        if (series[k].first >= x) {
            const auto& [x0, y0] = series[k - 1];
            const auto& [x1, y1] = series[k];
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
        }
    return series.back().second;
}

struct FrontComparison {
    double worst_error = 0;           // largest |Z - Z_data| / Z_data over T in [0.5, 3]
    double origin_shift = 0;          // the experiment's delay in T that fits best (least squares)
    double worst_shifted_error = 0;   // the largest error once the data's T is moved by that delay
    double speed = 0;                 // dZ/dT of the run over T in [2.5, 3]
    double data_speed = 0;            // dZ/dT of the data over T in [2.5, 3]
    std::int64_t wall_crossings = 0;  // fluid points that crossed into the tank's walls
    std::int64_t steps = 0;           // the run's time steps
};

// Relative errors of the run's front against the data over T in [0.5, 3],
// with the data's time origin moved later by `shift` (the run at T - shift).
std::vector<double> front_errors(const std::vector<std::pair<double, double>>& front,
                                 const std::vector<std::pair<double, double>>& data, double shift) {
    std::vector<double> errors;
    for (const auto& [t, z] : data)
        if (t >= 0.5 && t <= 3.0)
            errors.push_back((interpolate(front, t - shift) - z) / z);
    return errors;
}

// The dam-break front Z(T) of a run against the data: as it stands, and with
// the one time shift that fits best. The experiment's clock did not start
// where an instantaneous release does (freeing a real column takes time, and
// the first frame's instant is not the release's), so its curve lags the
// model's by a delay;
// the shift is searched in [0, 0.5] (a delay, never a lead) and must come out
// small for the comparison to mean anything (the tests bound it).
FrontComparison compare_front(swell::LoadedScene scene, double a) {
    swell::Simulation simulation(scene);
    const double time_scale = std::sqrt(2 * 9.81 / a);
    std::vector<std::pair<double, double>> front;  // (T, Z)
    front.emplace_back(0, swell::Probes::surge_front(simulation, 0) / a);
    run(simulation, [&](const swell::Simulation& s) {
        front.emplace_back(s.time() * time_scale, swell::Probes::surge_front(s, 0) / a);
    });
    FrontComparison c;
    const auto data = surge_front_data();
    double best_squares = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 500; ++k) {
        double squares = 0;
        for (const auto& [t, z] : data)
            if (t >= 0.5 && t <= 3.0)
                squares += std::pow(interpolate(front, t - 0.001 * k) - z, 2);
        if (squares < best_squares) {
            best_squares = squares;
            c.origin_shift = 0.001 * k;
        }
    }
    const std::vector<double> raw = front_errors(front, data, 0);
    const std::vector<double> shifted = front_errors(front, data, c.origin_shift);
    std::size_t k = 0;
    for (const auto& [t, z] : data) {
        if (t < 0.5 || t > 3.0)
            continue;
        c.worst_error = std::max(c.worst_error, std::abs(raw[k]));
        c.worst_shifted_error = std::max(c.worst_shifted_error, std::abs(shifted[k]));
        std::printf(
            "  T = %.2f  Z data %.2f  swell %.3f  error %+.1f%%  shifted by %.3f: %+.1f%%\n", t, z,
            interpolate(front, t), 100 * raw[k], c.origin_shift, 100 * shifted[k]);
        ++k;
    }
    c.speed = (interpolate(front, 3.0) - interpolate(front, 2.5)) / 0.5;
    c.data_speed = (interpolate(data, 3.0) - interpolate(data, 2.5)) / 0.5;
    std::printf("  front speed over T in [2.5, 3]: swell %.3f, data %.3f\n", c.speed, c.data_speed);
    c.wall_crossings = simulation.wall_crossings().total_crossed();
    c.steps = simulation.steps();
    return c;
}

}  // namespace

// p = rho0 g (H - y) after settling: slope within 3%, bottom pressure within
// 5%, density within 1% of rho0, and the velocity noise decaying.
static void expect_hydrostatic_tank(const std::vector<std::string>& sets) {
    auto scene = load("hydrostatic/hydrostatic_2d.json", sets);
    swell::Simulation simulation(scene);
    const double rho0 = 1000, g = 9.81, depth = 0.2;
    std::vector<double> kinetic;  // every 0.1 s
    double next = 0.1;
    run(simulation, [&](const swell::Simulation& s) {
        if (s.time() + 1e-9 >= next) {
            kinetic.push_back(s.kinetic_energy());
            next += 0.1;
        }
    });
    // Least-squares fit p = A + B y over the fluid points at the end.
    const auto& p = simulation.particles();
    const double* y = p.vector(swell::field::position).c[1];
    const double* pressure = p.scalar(swell::field::pressure);
    double n = 0, sy = 0, sp = 0, syy = 0, syp = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind()[i] != Kind::Fluid)
            continue;
        n += 1;
        sy += y[i];
        sp += pressure[i];
        syy += y[i] * y[i];
        syp += y[i] * pressure[i];
    }
    const double slope = (n * syp - sy * sp) / (n * syy - sy * sy);
    const double bottom = (sp - slope * sy) / n;
    std::printf(
        "slope %.1f Pa/m (exact %.1f), bottom %.1f Pa (exact %.1f), max density deviation %.4f\n",
        -slope, rho0 * g, bottom, rho0 * g * depth, simulation.max_density_deviation());
    EXPECT_NEAR(-slope / (rho0 * g), 1.0, 0.03);
    EXPECT_NEAR(bottom / (rho0 * g * depth), 1.0, 0.05);
    EXPECT_LT(simulation.max_density_deviation(), 0.01);
    EXPECT_EQ(simulation.wall_crossings().total_crossed(), 0);
    // Noise decays: the kinetic energy of the last half second is below the
    // peak of the first second, and small against the potential energy scale
    // of a 0.2 m column (rho0 g H^2 / 2 * width = 98 J per metre).
    ASSERT_GE(kinetic.size(), 20u);
    const double early = *std::max_element(kinetic.begin(), kinetic.begin() + 10);
    const double late = *std::max_element(kinetic.end() - 5, kinetic.end());
    std::printf("kinetic energy: peak of the first second %.3g J, of the last half second %.3g J\n",
                early, late);
    EXPECT_LT(late, early);
    EXPECT_LT(late, 1e-3 * 98.0);
}

TEST(Hydrostatic, Tank2dPressureGrowsLinearlyWithDepth) {
    expect_hydrostatic_tank({});
}

// The same bounds with the pair sums in single precision (/fluid/precision):
// their rounding (1e-7 of a term) is far below the 1% the bounds allow.
TEST(Hydrostatic, Tank2dInSinglePrecisionPressureGrowsLinearlyWithDepth) {
    expect_hydrostatic_tank({"/fluid/precision=single"});
}

// The same bounds with density diffusion on (Fourtakas et al.'s form, which
// leaves the hydrostatic density gradient alone, as it must here).
TEST(Hydrostatic, Tank2dWithDensityDiffusionPressureGrowsLinearlyWithDepth) {
    expect_hydrostatic_tank({"/fluid/density_diffusion=\"fourtakas\""});
}

// Total fluid mass in a closed tank: points are neither lost nor created and
// their masses are constant, so the sum is constant to the last bit.
TEST(Conservation, MassInAClosedTank) {
    auto scene = load("hydrostatic/hydrostatic_2d.json", {"/time/end=0.1"});
    swell::Simulation simulation(scene);
    const double mass = simulation.total_mass();
    const std::size_t fluid = simulation.particles().count(Kind::Fluid);
    run(simulation, [&](const swell::Simulation& s) {
        ASSERT_EQ(s.total_mass(), mass);
        ASSERT_EQ(s.particles().count(Kind::Fluid), fluid);
    });
}

// Momentum in a periodic box without gravity: the anti-symmetrised pressure
// force is equal and opposite for every pair, so the total momentum of two
// shearing, colliding streams stays at its initial value (zero) to rounding.
TEST(Conservation, MomentumInAPeriodicBox) {
    auto scene = load("../tests/scenes/periodic_streams_2d.json");
    swell::Simulation simulation(scene);
    const auto momentum = [](const swell::Simulation& s) {
        const auto& p = s.particles();
        const auto u = p.vector(swell::field::velocity_half);
        const double* m = p.scalar(swell::field::mass);
        double px = 0, py = 0, scale = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            px += m[i] * u.c[0][i];
            py += m[i] * u.c[1][i];
            scale += m[i] * std::hypot(u.c[0][i], u.c[1][i]);
        }
        return std::array<double, 3>{px, py, scale};
    };
    double worst = 0, scale = 0;
    run(simulation, [&](const swell::Simulation& s) {
        const auto [px, py, sc] = momentum(s);
        worst = std::max(worst, std::hypot(px, py));
        scale = std::max(scale, sc);
    });
    std::printf("largest |total momentum| %.3g against sum m|u| %.3g\n", worst, scale);
    EXPECT_GT(simulation.max_density_deviation(), 1e-4);  // the streams did interact
    // Rounding: each step adds ~N eps sum m|u|; over 1000 steps 1e-10 is a generous bound.
    EXPECT_LT(worst, 1e-10 * scale);
}

// The Martin & Moyce surge front. As it stands, the converged inviscid front
// (a/25 and a/50 agree within 2%) runs up to 17-18% ahead of the data near
// T = 1.2 and 8-10% ahead at T = 3, at the measured speed: the whole curve is
// the data's moved earlier by one delay. Moving the data's time origin by the
// best-fitting delay (T 0.22 at a/25, 0.25 at a/50: 12-14 ms in the
// experiment, about the time it takes to free the column) puts every point
// within 4%. The tests hold the shifted front within 10% (15% for
// the coarse 3D scene), the delay in [0.1, 0.4] (a longer one would be a fit,
// not a release), the unshifted front within 20%, and the late speed within
// 10% (15% in 3D) of the measured speed (docs/decisions.md).
TEST(DamBreak, Front2dFollowsMartinMoyce) {
    const FrontComparison c = compare_front(load("dam_break/dam_break_2d.json"), 0.1);
    EXPECT_LT(c.worst_shifted_error, 0.10);
    EXPECT_GE(c.origin_shift, 0.1);
    EXPECT_LE(c.origin_shift, 0.4);
    EXPECT_LT(c.worst_error, 0.20);
    EXPECT_NEAR(c.speed / c.data_speed, 1.0, 0.10);
    EXPECT_EQ(c.wall_crossings, 0);
}

// With density diffusion on (delta = 0.1, both forms), the same bounds: the
// term smooths the pressure, it does not slow the front (docs/decisions.md
// gives the three fronts side by side).
TEST(DamBreak, Front2dWithDensityDiffusionFollowsMartinMoyce) {
    for (const std::string form : {"molteni_colagrossi", "fourtakas"}) {
        const FrontComparison c = compare_front(
            load("dam_break/dam_break_2d.json", {"/fluid/density_diffusion=\"" + form + "\""}),
            0.1);
        EXPECT_LT(c.worst_shifted_error, 0.10) << form;
        EXPECT_GE(c.origin_shift, 0.1) << form;
        EXPECT_LE(c.origin_shift, 0.4) << form;
        EXPECT_LT(c.worst_error, 0.20) << form;
        EXPECT_NEAR(c.speed / c.data_speed, 1.0, 0.10) << form;
        EXPECT_EQ(c.wall_crossings, 0) << form;
    }
}

// The 2D front with the pair sums in single precision: the same bounds, and
// its largest error against the data within 1% (of Z) of the double run's.
namespace {
// A variant c of the 2D front meets the 2D front's bounds against the data
// and stays within 1% of the default run d's largest error, and within 2.5%
// of it once each is shifted by its own fitted delay: the fit is the
// sensitive part (since the dry floor starts at rest density, 2026-12-22, the
// CFL run's delay came out 0.241 against the fixed step's 0.204, at fronts
// that agree to 0.1% at T = 0.84 and 1.19, and the shifted errors 2.8% and
// 5.1%).
void expect_bounds_as_the_default_run(const FrontComparison& c, const FrontComparison& d) {
    EXPECT_LT(c.worst_shifted_error, 0.10);
    EXPECT_LT(c.worst_error, 0.20);
    EXPECT_NEAR(c.speed / c.data_speed, 1.0, 0.10);
    EXPECT_NEAR(c.worst_error, d.worst_error, 0.01);
    EXPECT_NEAR(c.worst_shifted_error, d.worst_shifted_error, 0.025);
}
}  // namespace

TEST(DamBreak, Front2dInSinglePrecisionFollowsMartinMoyceAsDoubleDoes) {
    const FrontComparison d = compare_front(load("dam_break/dam_break_2d.json"), 0.1);
    const FrontComparison c =
        compare_front(load("dam_break/dam_break_2d.json", {"/fluid/precision=single"}), 0.1);
    expect_bounds_as_the_default_run(c, d);
    // Runs are deterministic: the same front to the last bit would mean the
    // scene's /fluid/precision never reached the pair loops.
    EXPECT_NE(c.worst_error, d.worst_error);
}

// The same column with DualSPHysics's CFL step (/time/step_rule "cfl", CFL
// 0.2) instead of the fixed tau: the front must meet the same bounds and stay
// close to the fixed step's errors (above; chart 1: 17.4% both), and the steps
// must have been the rule's (here more of them: c0 = 20 m/s is under ten
// times the front's speed).
TEST(DamBreak, Front2dWithTheCflStepFollowsMartinMoyceAsTheFixedStepDoes) {
    const FrontComparison d = compare_front(load("dam_break/dam_break_2d.json"), 0.1);
    const FrontComparison c = compare_front(
        load("dam_break/dam_break_2d.json", {"/time/step_rule=cfl", "/time/step=0.001"}), 0.1);
    expect_bounds_as_the_default_run(c, d);
    EXPECT_GT(c.steps, d.steps);
}

// The same column in 3D at coarse resolution (a / 10), to T = 3.
TEST(DamBreak, Front3dCoarseFollowsMartinMoyce) {
    const FrontComparison c =
        compare_front(load("dam_break/dam_break_3d.json", {"/time/end=0.215"}), 0.1);
    EXPECT_LT(c.worst_shifted_error, 0.15);
    EXPECT_GE(c.origin_shift, 0.1);
    EXPECT_LE(c.origin_shift, 0.4);
    EXPECT_LT(c.worst_error, 0.20);
    EXPECT_NEAR(c.speed / c.data_speed, 1.0, 0.15);
    EXPECT_EQ(c.wall_crossings, 0);
}

// A wave gauge (/probes/surface) over still water reads its surface: the
// hydrostatic tank's water, 0.2 m deep from y = 0. The scene starts it
// compressed hydrostatically (/fluid/hydrostatic_surface), m = rho0 dx^2 at
// a density that grows with depth, so the volume m/rho of the column is its
// depth less the mean compression, rho0 g H / (2 rho0 c^2) = 2.45e-3 of H: the
// gauge must read that level, 0.19951 (to the Tait law's second order), at
// t = 0 and, the whole width's volume being conserved, after 0.5 s; a box
// over part of the width reads it too, but for the sloshing of the first
// second (1% of H allowed).
TEST(WaveGauge, ReadsTheLevelOfStillWater) {
    auto scene = load("hydrostatic/hydrostatic_2d.json", {"/time/end=0.5"});
    swell::Simulation s(scene);
    const swell::Probes::SurfaceGauge whole{{0, 0, 0}, {0.5, 0.3, 0}, 1};
    const swell::Probes::SurfaceGauge part{{0.1, 0, 0}, {0.3, 0.3, 0}, 1};
    const double compressed = 0.2 * (1 - 1000 * 9.81 * 0.2 / (2 * 20 * 20 * 1000));
    EXPECT_NEAR(swell::Probes::surface_height(s, whole), compressed, 2e-5);
    EXPECT_NEAR(swell::Probes::surface_height(s, part), compressed, 2e-5);
    while (!s.finished())
        s.step();
    EXPECT_NEAR(swell::Probes::surface_height(s, whole), compressed, 2e-4);
    EXPECT_NEAR(swell::Probes::surface_height(s, part), compressed, 2e-3);
}
