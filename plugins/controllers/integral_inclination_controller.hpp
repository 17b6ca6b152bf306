// The paper's ODE control with the remedy its section 4 proposes for the
// shifted stable position (plugin type "integral_inclination"): theta~ is no
// longer fixed but nudged by the integral of the tracking error,
//   d theta~/dt = k_i (Z - Z~),   theta~ kept in [theta_min, theta_max],
// starting `integral_after` seconds after release (once the fast loop has
// settled: the paper's "pre-stable condition"). A fixed theta~ holds the
// board where the flow's equilibrium inclination theta_eq(Z) equals the
// controller's, an offset Z - Z~ = -(c/a) (theta_eq - theta~); integral
// action moves theta~ to theta_eq(Z~) and the offset to zero (docs/method.md,
// sections 7.2 and 7.3). With k_i = 0 and no `gains` it is ode_inclination
// exactly.
//
// `gains` ([a, b, c]) replaces the gains from mu and the poles, for gains
// designed on an identified plant with mu_v and mu_z (tools/identify_surfer.py).
// The sign of k_i: with mu > 0 (tilting the +z end up pushes the board to
// -z), a board past Z~ (Z > Z~) needs a larger theta~.
#pragma once

#include "inclination_with_integral.hpp"

namespace swell::plugins {

class IntegralInclinationController final : public InclinationWithIntegral {
  public:
    static constexpr const char* type_name = "integral_inclination";
    static constexpr const char* summary =
        "ode_inclination with theta~ nudged by the integral of Z - Z~ (the paper's remedy for "
        "the shifted stable position), optional gains [a, b, c]";
    static std::vector<ParameterSpec> parameters();
    IntegralInclinationController(const Parameters& p, const PluginContext& context);
};

}  // namespace swell::plugins
