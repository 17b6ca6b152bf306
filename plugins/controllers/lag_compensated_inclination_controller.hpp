// The paper's ODE control redesigned for a board that does not take the
// commanded inclination at once (plugin type "lag_compensated_inclination").
// The paper places the poles of eq. (2)-(4) as if theta^ = theta; in the
// flow theta^ follows theta with a lag (the surfer's feet tilt a board the
// water holds), identified as a first-order lag
//   d theta^/dt = (theta - theta^) / tau
// (tools/identify_surfer.py; docs/results/controllers.md). With tau = 0.16 s
// the paper's gains (mu = 5) on the plant identified from the Table 1 runs
// (mu = 7.2, mu_v = 0.7, mu_z = -0.2) leave a lightly damped pair,
// -1.3 +- 4.9i (docs/method.md, section 7.4).
// This controller places all five poles of the loop with the lag and with
// integral action on theta~, using a fourth gain on the observed inclination:
//   theta'  = a (Z - Z~) + b (V - V~) + c (theta - theta~) + d (theta^ - theta~),
//   theta~' = k_i (Z - Z~)   (bounded, from integral_after on),
// on the plant dV/dt = -mu theta^ - mu_v V - mu_z Z - mu_0. Its
// characteristic polynomial is, with k = 1/tau,
//   s (s^2 + (k - c) s - k (c + d)) (s^2 + mu_v s + mu_z)
//     + mu k (b s^2 + a s - (c + d) k_i),
// so matching it to the asked poles gives c, d, b, a and k_i in turn
// (place_poles). The integral removes the offset a fixed theta~ leaves, at a
// rate the design chooses rather than one tuned by hand. The force split is
// the paper's.
#pragma once

#include <array>

#include "inclination_with_integral.hpp"

namespace swell::plugins {

class LagCompensatedInclinationController final : public InclinationWithIntegral {
  public:
    static constexpr const char* type_name = "lag_compensated_inclination";
    static constexpr const char* summary =
        "ode_inclination with five poles placed on the plant with the lag of theta^ behind "
        "theta, integral action on theta~ included";
    static std::vector<ParameterSpec> parameters();
    LagCompensatedInclinationController(const Parameters& p, const PluginContext& context);

    struct Gains {
        double a, b, c, d, k_i;
    };
    // The gains placing `poles` for the plant (mu, mu_v, mu_z) with lag tau.
    static Gains place_poles(double mu, double mu_v, double mu_z, double tau,
                             const std::array<double, 5>& poles);

  private:
    static Gains designed_gains(const Parameters& p);
};

}  // namespace swell::plugins
