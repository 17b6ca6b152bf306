#include "periodic_boundary.hpp"

SWELL_PLUGIN("boundaries", "1.0") {
    registrar.add<swell::plugins::PeriodicBoundary>();
}
