#include "lag_compensated_inclination_controller.hpp"

#include <algorithm>
#include <stdexcept>

namespace swell::plugins {

namespace {

// The inner ODE controller takes three poles of its own; this controller's
// four are used here instead, so the inner one is made without them.
OdeInclinationController inner_controller(const Parameters& p, const PluginContext& context) {
    Json values = p.json();
    values.erase("poles");
    return OdeInclinationController(Parameters(values, p.pointer()), context);
}

std::array<double, 5> five_poles(const Parameters& p) {
    const std::vector<double> poles = p.numbers("poles");
    if (poles.size() != 5)
        throw std::invalid_argument(
            "'poles' needs exactly five values (the loop with the lag and "
            "the integral), found " +
            std::to_string(poles.size()));
    for (double pole : poles)
        if (!(pole < 0))
            throw std::invalid_argument("every pole must be negative (a stable loop), found " +
                                        nlohmann::json(pole).dump());
    return {poles[0], poles[1], poles[2], poles[3], poles[4]};
}

}  // namespace

LagCompensatedInclinationController::Gains LagCompensatedInclinationController::designed_gains(
    const Parameters& p) {
    return place_poles(p.number("mu"), p.number("mu_v"), p.number("mu_z"), p.number("lag_time"),
                       five_poles(p));
}

std::vector<ParameterSpec> LagCompensatedInclinationController::parameters() {
    std::vector<ParameterSpec> p = OdeInclinationController::parameters();
    std::erase_if(p, [](const ParameterSpec& s) { return s.name == "poles"; });
    p.push_back(number_list("poles")
                    .default_value(Json::array({-2.0, -3.0, -4.0, -5.0, -8.0}))
                    .describe("five real closed-loop poles [1/s] of the model with the lag and "
                              "the integral"));
    p.push_back(number("lag_time")
                    .default_value(0.16)
                    .greater_than(0)
                    .unit_of("s")
                    .describe("tau of d theta^/dt = (theta - theta^) / tau, the lag of the "
                              "board's inclination behind the commanded one "
                              "(tools/identify_surfer.py fits it; 0.16 s in the surfing flow)"));
    p.push_back(number("mu_v").default_value(0.0).unit_of("1/s").describe(
        "mu_v of the plant dV/dt = -mu theta^ - mu_v V - mu_z Z - mu_0 (a drag on V)"));
    p.push_back(number("mu_z").default_value(0.0).unit_of("1/s^2").describe(
        "mu_z of the plant (a restoring force on Z)"));
    TargetInclinationIntegrator::declare(p, /*with_gain=*/false);
    return p;
}

LagCompensatedInclinationController::Gains LagCompensatedInclinationController::place_poles(
    double mu, double mu_v, double mu_z, double tau, const std::array<double, 5>& poles) {
    // The asked polynomial prod (s - p_n) = s^5 + r[1] s^4 + ... + r[5].
    std::array<double, 6> r = {1, 0, 0, 0, 0, 0};
    for (int n = 0; n < 5; ++n)
        for (int k = n + 1; k >= 1; --k)
            r[k] -= poles[n] * r[k - 1];
    const double k = 1 / tau;
    // s (s^2 + e1 s + e0)(s^2 + mu_v s + mu_z) + mu k (b s^2 + a s - (c + d) k_i),
    // with e1 = k - c and e0 = -k (c + d).
    Gains g{};
    const double e1 = r[1] - mu_v;
    const double e0 = r[2] - mu_z - e1 * mu_v;
    g.b = (r[3] - e1 * mu_z - e0 * mu_v) / (mu * k);
    g.a = (r[4] - e0 * mu_z) / (mu * k);
    g.c = k - e1;
    g.d = -e0 / k - g.c;
    g.k_i = r[5] / (e0 * mu);
    return g;
}

LagCompensatedInclinationController::LagCompensatedInclinationController(
    const Parameters& p, const PluginContext& context)
    : InclinationWithIntegral(
          inner_controller(p, context),
          TargetInclinationIntegrator(p, p.number("target_theta"), designed_gains(p).k_i)) {
    // The integrator above needed k_i before this body could run; the
    // design is a few multiplications, so it is done again rather than kept.
    const Gains g = designed_gains(p);
    inner_.set_gains(g.a, g.b, g.c, g.d);
}

}  // namespace swell::plugins
