// Integral action on the target inclination, shared by the controllers that
// use it (integral_inclination, lag_compensated_inclination):
//   d theta~/dt = k_i (Z - Z~),   theta~ kept in [theta_min, theta_max],
// from `integral_after` seconds after release. A fixed theta~ holds the
// board where the flow's equilibrium inclination theta_eq(Z) meets the
// controller's, away from Z~; the integral moves theta~ to theta_eq(Z~).
#pragma once

#include <vector>

#include "swell/parameters.hpp"

namespace swell::plugins {

class TargetInclinationIntegrator {
  public:
    // Adds integral_after, target_theta_min, target_theta_max and, unless a
    // controller designs k_i itself, integral_gain.
    static void declare(std::vector<ParameterSpec>& parameters, bool with_gain = true);
    // Checks the bounds against each other and against the starting theta~;
    // k_i from integral_gain.
    TargetInclinationIntegrator(const Parameters& parameters, double initial_target_theta);
    // k_i given by the controller's design.
    TargetInclinationIntegrator(const Parameters& parameters, double initial_target_theta,
                                double gain);

    // theta~ for the next step, after a step of dt with tracking error Z - Z~.
    double advance(double target_theta, double tracking_error, double dt);

    double controlled_time() const { return controlled_time_; }
    void set_controlled_time(double t) { controlled_time_ = t; }

  private:
    double gain_, after_, min_, max_;
    double controlled_time_ = 0;  // since release
};

}  // namespace swell::plugins
