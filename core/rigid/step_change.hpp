// When the time step changes (step_rule "cfl"), a body's half-step
// velocities, held at t - tau'/2 for the step tau' that brought it to t, are
// moved to t - tau/2 for the step tau about to be taken:
//   U(t - tau/2) = U(t - tau'/2) + A(t) (tau' - tau)/2,
// and the body-frame angular velocity likewise with Euler's equations' rate.
// A leapfrog integrator then kicks by tau from there, which is the kick
// (tau' + tau)/2 that the fluid's points get (fluid/leapfrog.hpp), with no
// change to the rigid_integrator interface: it sees a state whose half-step
// velocities belong to the step it is asked to take.
#pragma once

#include "swell/rigid_integrator.hpp"

namespace swell {

void move_half_step_velocities(RigidBodyState& state, const RigidLoads& loads, double previous_dt,
                               double dt);

}  // namespace swell
