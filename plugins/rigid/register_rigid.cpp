#include "omelyan_leapfrog_integrator.hpp"
#include "quaternion_runge_kutta_integrator.hpp"

SWELL_PLUGIN("rigid", "1.0") {
    registrar.add<swell::plugins::OmelyanLeapfrogIntegrator>();
    registrar.add<swell::plugins::QuaternionRungeKuttaIntegrator>();
}
