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
    : InclinationWithIntegral(OdeInclinationController(p, context),
                              TargetInclinationIntegrator(p, p.number("target_theta"))) {
    if (p.has("gains")) {
        const std::vector<double> g = p.numbers("gains");
        if (g.size() != 3)
            throw std::invalid_argument("'gains' needs exactly three values [a, b, c]");
        inner_.set_gains(g[0], g[1], g[2]);
    }
}

}  // namespace swell::plugins
