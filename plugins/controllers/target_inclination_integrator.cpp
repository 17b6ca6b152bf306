#include "target_inclination_integrator.hpp"

#include <algorithm>
#include <stdexcept>

namespace swell::plugins {

void TargetInclinationIntegrator::declare(std::vector<ParameterSpec>& p, bool with_gain) {
    if (with_gain)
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
}

TargetInclinationIntegrator::TargetInclinationIntegrator(const Parameters& p,
                                                         double initial_target_theta)
    : TargetInclinationIntegrator(p, initial_target_theta, p.number("integral_gain")) {}

TargetInclinationIntegrator::TargetInclinationIntegrator(const Parameters& p,
                                                         double initial_target_theta, double gain)
    : gain_(gain),
      after_(p.number("integral_after")),
      min_(p.number("target_theta_min")),
      max_(p.number("target_theta_max")) {
    if (min_ > max_)
        throw std::invalid_argument("target_theta_min must not exceed target_theta_max");
    if (initial_target_theta < min_ || initial_target_theta > max_)
        throw std::invalid_argument(
            "target_theta must lie in [target_theta_min, "
            "target_theta_max]");
}

double TargetInclinationIntegrator::advance(double target_theta, double tracking_error, double dt) {
    if (controlled_time_ >= after_ && gain_ != 0)
        target_theta = std::clamp(target_theta + gain_ * tracking_error * dt, min_, max_);
    controlled_time_ += dt;
    return target_theta;
}

}  // namespace swell::plugins
