#include "integral_inclination_controller.hpp"

#include <algorithm>
#include <stdexcept>

namespace swell::plugins {

std::vector<ParameterSpec> IntegralInclinationController::parameters() {
    std::vector<ParameterSpec> p = OdeInclinationController::parameters();
    p.push_back(number("integral_gain")
                    .default_value(0.5)
                    .unit_of("rad/(m s)")
                    .describe("k_i of d theta~/dt = k_i (Z - Z~); 0 keeps theta~ fixed"));
    p.push_back(number("integral_after")
                    .default_value(0.3)
                    .at_least(0)
                    .unit_of("s")
                    .describe("time after release before theta~ starts to move"));
    p.push_back(number("target_theta_min")
                    .default_value(-0.4)
                    .unit_of("rad")
                    .describe("lower bound of theta~ (anti-windup)"));
    p.push_back(number("target_theta_max")
                    .default_value(0.0)
                    .unit_of("rad")
                    .describe("upper bound of theta~ (anti-windup)"));
    p.push_back(number_list("gains").optional().describe(
        "[a, b, c] of d theta/dt = a (Z - Z~) + b (V - V~) + c (theta - theta~), instead of "
        "those from mu and the poles (e.g. from tools/identify_surfer.py)"));
    return p;
}

IntegralInclinationController::IntegralInclinationController(const Parameters& p,
                                                             const PluginContext& context)
    : inner_(p, context),
      integral_gain_(p.number("integral_gain")),
      integral_after_(p.number("integral_after")),
      theta_min_(p.number("target_theta_min")),
      theta_max_(p.number("target_theta_max")) {
    if (theta_min_ > theta_max_)
        throw std::invalid_argument("target_theta_min must not exceed target_theta_max");
    if (inner_.target_theta() < theta_min_ || inner_.target_theta() > theta_max_)
        throw std::invalid_argument(
            "target_theta must lie in [target_theta_min, "
            "target_theta_max]");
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
    if (controlled_time_ >= integral_after_ && integral_gain_ != 0) {
        const double error = inner_.report().at("tracking_error");
        inner_.set_target_theta(std::clamp(inner_.target_theta() + integral_gain_ * error * dt,
                                           theta_min_, theta_max_));
    }
    controlled_time_ += dt;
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
            {"controlled_time", controlled_time_}};
}

void IntegralInclinationController::restore_state(const Json& state) {
    inner_.restore_state(state.at("inner"));
    inner_.set_target_theta(state.at("target_theta").get<double>());
    controlled_time_ = state.at("controlled_time").get<double>();
}

}  // namespace swell::plugins
