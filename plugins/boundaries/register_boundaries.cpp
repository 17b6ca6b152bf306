#include "damping_zone.hpp"
#include "drain_boundary.hpp"
#include "free_boundary.hpp"
#include "inflow_boundary.hpp"
#include "periodic_boundary.hpp"
#include "piston_wavemaker.hpp"
#include "wall_patch.hpp"

SWELL_PLUGIN("boundaries", "1.3") {
    registrar.add<swell::plugins::PeriodicBoundary>();
    registrar.add<swell::plugins::InflowBoundary>();
    registrar.add<swell::plugins::FreeBoundary>();
    registrar.add<swell::plugins::WallPatch>();
    registrar.add<swell::plugins::DrainBoundary>();
    registrar.add<swell::plugins::PistonWavemaker>();
    registrar.add<swell::plugins::DampingZone>();
}
