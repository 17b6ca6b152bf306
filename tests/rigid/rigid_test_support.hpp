// Shared pieces of the rigid-integrator tests: the real plugin, loaded through
// the registry, and the torque-free asymmetric top with its closed form.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "plugin/plugin_registry.hpp"
#include "swell/rigid_integrator.hpp"

#ifndef SWELL_TEST_PLUGIN_DIR
#error "SWELL_TEST_PLUGIN_DIR must name the build's plugin folder (see tests/rigid/CMakeLists.txt)"
#endif

namespace rigid_test {

constexpr double pi = 3.14159265358979323846;

inline swell::PluginRegistry& registry() {
    static swell::PluginRegistry instance({std::filesystem::path(SWELL_TEST_PLUGIN_DIR)});
    return instance;
}

// The resolved parameters of each type (defaults filled in, as the scene
// validator would), with `overrides` merged over them.
inline std::unique_ptr<swell::RigidIntegrator> make_integrator(
    const std::string& name, const swell::Json& overrides = swell::Json::object()) {
    swell::Json json = swell::Json::object();
    if (name == "omelyan_leapfrog")
        json = {{"tolerance", 1e-12}, {"max_iterations", 50}};
    json.update(overrides);
    swell::PluginContext context;
    context.dimension = 3;
    context.pointer = "/bodies/0/integrator";
    return registry().create<swell::RigidIntegrator>(
        name, swell::Parameters(json, "/bodies/0/integrator"), context);
}

// A fixed, non-trivial rotation, so that body and space frames differ.
inline Eigen::Matrix3d tilted() {
    return Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
}

// A rigid body at rest at the origin with orientation R0, body-frame angular
// velocity w0 and principal inertia J.
inline swell::RigidBodyState body(const Eigen::Vector3d& inertia, const Eigen::Matrix3d& r0,
                                  const Eigen::Vector3d& w0_body, double mass = 1.0) {
    swell::RigidBodyState s;
    s.mass = mass;
    s.principal_inertia = inertia;
    s.orientation = r0;
    s.angular_velocity = r0 * w0_body;
    return s;
}

inline Eigen::Vector3d body_angular_velocity(const swell::RigidBodyState& s) {
    return s.orientation.transpose() * s.angular_velocity;
}

inline std::string join(const std::vector<double>& values) {
    std::string text;
    char buffer[32];
    for (double v : values) {
        std::snprintf(buffer, sizeof buffer, "%s%.2e", text.empty() ? "" : " ", v);
        text += buffer;
    }
    return text;
}

inline double rotational_energy(const swell::RigidBodyState& s) {
    const Eigen::Vector3d w = body_angular_velocity(s);
    return 0.5 * w.dot(s.principal_inertia.cwiseProduct(w));
}

inline Eigen::Vector3d angular_momentum(const swell::RigidBodyState& s) {
    return s.orientation * s.principal_inertia.cwiseProduct(body_angular_velocity(s));
}

// The interval between successive sign changes of w_2 of a torque-free top
// with energy E and |angular momentum|^2 = M2 (Landau & Lifshitz, Mechanics,
// section 37): the components are periodic with
//   T = 4 K(k) sqrt(J1 J2 J3 / ((J3 - J2)(M^2 - 2 E J1))),
//   k^2 = (J2 - J1)(2 E J3 - M^2) / ((J3 - J2)(M^2 - 2 E J1))
// for M^2 > 2 E J2 (w2 ~ sn), J1 and J3 swapped for M^2 < 2 E J2 (w2 ~ sn
// again); sn changes sign twice per period, so the interval is T / 2.
inline double flip_interval(const Eigen::Vector3d& j, double energy, double m2) {
    double j1 = j(0), j2 = j(1), j3 = j(2);
    if (m2 < 2.0 * energy * j2)
        std::swap(j1, j3);
    const double k2 = (j2 - j1) * (2.0 * energy * j3 - m2) / ((j3 - j2) * (m2 - 2.0 * energy * j1));
    const double period = 4.0 * std::comp_ellint_1(std::sqrt(k2)) *
                          std::sqrt(j1 * j2 * j3 / ((j3 - j2) * (m2 - 2.0 * energy * j1)));
    return 0.5 * period;
}

// What a torque-free run measured.
struct TopRun {
    std::vector<double> crossings;        // times where w_2 changes sign
    double energy_max_change = 0;         // max |E - E0| / E0 over full steps
    double energy_trend = 0;              // least-squares slope of E times the duration, / E0
    double momentum_max_change = 0;       // max |L - L0| / |L0|, L = R J w in the space frame
    double orthogonality = 0;             // max |R^T R - I| (largest entry) at the end
    std::vector<double> energy_window;    // max |E - E0| / E0 within each window
    std::vector<double> momentum_window;  // max |L - L0| / |L0| within each window
    std::map<int, long> iterations;       // histogram of fixed-point iterations per step
    long not_converged = 0;
};

// Runs the torque-free top J, w0 (body) from orientation R0 for `steps` steps
// of dt, with the energy and momentum errors also kept per window of
// `window` steps (one period, to tell a bounded oscillation from a drift).
inline TopRun run_top(swell::RigidIntegrator& integrator, const Eigen::Vector3d& j,
                      const Eigen::Matrix3d& r0, const Eigen::Vector3d& w0, double dt, long steps,
                      long window) {
    swell::RigidBodyState s = body(j, r0, w0);
    const swell::RigidLoads no_loads;
    const double e0 = rotational_energy(s);
    const Eigen::Vector3d l0 = angular_momentum(s);
    TopRun run;
    // Least-squares sums for E(t) = a + b t.
    double st = 0, se = 0, stt = 0, ste = 0;
    // w_2 after step n is the half-step value w^(t_n + dt/2) (t_n = n dt).
    double previous_w2 = 0, previous_time = 0;
    for (long n = 0; n < steps; ++n) {
        const swell::RigidStepReport report = integrator.step(s, no_loads, dt, n == 0);
        ++run.iterations[report.iterations];
        if (!report.converged)
            ++run.not_converged;
        const double half_time = (static_cast<double>(n) + 0.5) * dt;
        const double w2 = s.angular_velocity_body_half.y();
        if (n > 0 && (w2 > 0) != (previous_w2 > 0))
            run.crossings.push_back(previous_time +
                                    (half_time - previous_time) * previous_w2 / (previous_w2 - w2));
        previous_w2 = w2;
        previous_time = half_time;

        const double t = static_cast<double>(n + 1) * dt;
        const double e = rotational_energy(s) - e0;  // the change, so the sums keep precision
        const double l = (angular_momentum(s) - l0).norm() / l0.norm();
        run.energy_max_change = std::max(run.energy_max_change, std::abs(e) / e0);
        run.momentum_max_change = std::max(run.momentum_max_change, l);
        if (n % window == 0) {
            run.energy_window.push_back(0.0);
            run.momentum_window.push_back(0.0);
        }
        run.energy_window.back() = std::max(run.energy_window.back(), std::abs(e) / e0);
        run.momentum_window.back() = std::max(run.momentum_window.back(), l);
        st += t;
        se += e;
        stt += t * t;
        ste += t * e;
    }
    const double count = static_cast<double>(steps);
    const double slope = (count * ste - st * se) / (count * stt - st * st);
    run.energy_trend = std::abs(slope) * count * dt / e0;
    run.orthogonality = (s.orientation.transpose() * s.orientation - Eigen::Matrix3d::Identity())
                            .cwiseAbs()
                            .maxCoeff();
    return run;
}

}  // namespace rigid_test
