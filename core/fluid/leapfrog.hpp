// Phase "integrate" for the fluid: the paper's leapfrog (eqs. 8-11).
//
//   u(t + tau/2) = u(t - tau/2) + a(t) tau          (first step: u(0) + a(0) tau/2, eq. 11)
//   r(t + tau)   = r(t) + u(t + tau/2) tau
//   u(t + tau)   = u(t + tau/2) + a(t) tau/2        (the velocity the next rates use, eq. 10)
//
// The paper does not say how density is stepped. We advance it with the same
// scheme (rho at half steps kicked by drho/dt), so density and velocity share
// one time-centring; see docs/decisions.md.
#pragma once

#include "swell/particle_store.hpp"

namespace swell {

// Fluid points: velocity, position and density. Wall points: density only
// (they stay in place with their prescribed velocity).
void leapfrog_step(ParticleStore& particles, double dt, bool first_step);

}  // namespace swell
