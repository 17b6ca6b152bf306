// The fluid's time integrator: the paper's leapfrog (eqs. 8-11) for velocity
// and position, with density stepped like position.
//
//   kick:   u(t + tau/2) = u(t - tau/2) + a(t) tau       (first step: u(0) + a(0) tau/2, eq. 11)
//   drift:  r(t + tau)   = r(t) + u(t + tau/2) tau
//           rho(t + tau) = rho(t) + drho/dt[u(t + tau/2)] tau
//           u(t + tau)   = u(t + tau/2) + a(t) tau/2      (eq. 10: the full-step velocity)
//
// The paper does not say how density is stepped. Density is a configuration
// variable like position (in summation form rho = sum m W(r)), so it drifts
// with the half-step velocities, and the continuity equation is evaluated
// after the kick. Stepping it "like velocity" instead (half-step values kicked
// by a rate from the extrapolated full-step velocity) makes every acoustic
// mode grow by 1 + O((c k tau)^4) per step, while this scheme is neutrally
// stable up to c k tau = 2 (docs/decisions.md has the analysis).
#pragma once

#include "swell/particle_store.hpp"

namespace swell {

// Fluid points: u(t - tau'/2) -> u(t + tau/2) in "velocity_half", where
// tau' = previous_dt is the step that brought the points to t:
//   u(t + tau/2) = u(t - tau'/2) + a(t) (tau' + tau)/2,
// the leapfrog for a step that changes (step_rule "cfl"), which moves a point
// under a constant force exactly along its parabola whatever the steps; with
// tau' = tau it is the kick above.
void kick(ParticleStore& particles, double previous_dt, double dt, bool first_step);
// Fluid points: position, density and full-step velocity; wall points: density;
// ghosts: position, with their frozen velocity_half.
void drift(ParticleStore& particles, double dt);

}  // namespace swell
