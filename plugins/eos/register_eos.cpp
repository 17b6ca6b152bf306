#include "linear_equation_of_state.hpp"
#include "tait_equation_of_state.hpp"

SWELL_PLUGIN("eos", "1.0") {
    registrar.add<swell::plugins::TaitEquationOfState>();
    registrar.add<swell::plugins::LinearEquationOfState>();
}
