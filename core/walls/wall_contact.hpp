// Rigid bodies against walls. Rigid points feel only fluid points (the
// paper's coupling), so without this a body that sinks or is driven down
// passes through a wall unnoticed (a board under a user's own
// controller fell through the channel's floor). Each body touching a wall
// region (swell/domain.hpp) gets a spring-damper normal force at its points
// that reach it:
//   f_i = (M / n_c) (omega^2 delta_i - 2 zeta omega v_n,i) n,  f_i >= 0,
// delta_i how far point i is within spacing/2 of the wall (a point sits half
// a spacing inside the body's surface, as a wall point does inside the
// wall's), v_n,i its velocity along the wall's outward normal n, n_c the
// body's points touching that region. Sharing one whole-body stiffness
// M omega^2 among the points in contact keeps a corner as stiff as a face, so
// a body stops within (impact speed / omega) whether it lands flat or tilted;
// omega = 2 pi / (N tau) keeps the contact N time steps long (N = 20: the
// leapfrog is stable to omega tau < 2), zeta = 1 damps it critically. No
// friction: the walls are as smooth as the inviscid fluid's.
#pragma once

#include <vector>

#include "rigid/rigid_body.hpp"
#include "swell/domain.hpp"
#include "swell/particle_store.hpp"

namespace swell {

// Sets each body's contact_loads (force and torque about its centre of mass,
// from the points' body-frame offsets) and contact_points from the walls of
// `domain`; spacing is the fluid's, dt the time step.
void compute_wall_contact(const ParticleStore& particles, const Domain& domain,
                          std::vector<RigidBody>& bodies, double spacing, double dt);

}  // namespace swell
