#include "fixed_force_controller.hpp"
#include "integral_inclination_controller.hpp"
#include "lag_compensated_inclination_controller.hpp"
#include "ode_inclination_controller.hpp"

SWELL_PLUGIN("controllers", "1.0") {
    registrar.add<swell::plugins::OdeInclinationController>();
    registrar.add<swell::plugins::IntegralInclinationController>();
    registrar.add<swell::plugins::LagCompensatedInclinationController>();
    registrar.add<swell::plugins::FixedForceController>();
}
