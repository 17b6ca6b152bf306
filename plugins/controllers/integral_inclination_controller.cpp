#include "integral_inclination_controller.hpp"

#include <stdexcept>

namespace swell::plugins {

std::vector<ParameterSpec> IntegralInclinationController::parameters() {
    std::vector<ParameterSpec> p = OdeInclinationController::parameters();
    TargetInclinationIntegrator::declare(p);
    p.push_back(number_list("gains").optional().describe(
        "[a, b, c] of d theta/dt = a (Z - Z~) + b (V - V~) + c (theta - theta~), instead of "
        "those from mu and the poles (e.g. from tools/identify_surfer.py)"));
    return p;
}

IntegralInclinationController::IntegralInclinationController(const Parameters& p,
                                                             const PluginContext& context)
    : inner_(p, context), integrator_(p, inner_.target_theta()) {
    if (p.has("gains")) {
        const std::vector<double> g = p.numbers("gains");
        if (g.size() != 3)
            throw std::invalid_argument("'gains' needs exactly three values [a, b, c]");
        inner_.set_gains(g[0], g[1], g[2]);
    }
}

std::vector<PointForce> IntegralInclinationController::update(const RigidBodyState& body,
                                                              double time, double dt) {
    std::vector<PointForce> forces = inner_.update(body, time, dt);
    // The error of this step moves theta~ for the next: the inner ODE has
    // already used this step's theta~.
    inner_.set_target_theta(
        integrator_.advance(inner_.target_theta(), inner_.report().at("tracking_error"), dt));
    return forces;
}

std::map<std::string, double> IntegralInclinationController::report() const {
    std::map<std::string, double> r = inner_.report();
    r["target_theta"] = inner_.target_theta();
    return r;
}

Json IntegralInclinationController::save_state() const {
    return {{"inner", inner_.save_state()},
            {"target_theta", inner_.target_theta()},
            {"controlled_time", integrator_.controlled_time()}};
}

void IntegralInclinationController::restore_state(const Json& state) {
    inner_.restore_state(state.at("inner"));
    inner_.set_target_theta(state.at("target_theta").get<double>());
    integrator_.set_controlled_time(state.at("controlled_time").get<double>());
}

}  // namespace swell::plugins
