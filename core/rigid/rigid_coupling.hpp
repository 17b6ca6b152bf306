// How rigid bodies and the fluid act on each other (docs/method.md, section 5).
//
// Rigid points take part in the fluid's sums as points of density rho0 (so
// p = 0) and mass rho0 h^n, moving with their body. The fluid pushes each
// rigid point i with
//   f_i = -m_i c_V sum_j m_j (p_j / rho_j^2) grad_i W_ij,   c_V = h^n / V_i,
//   V_i = m_i / sum_j m_j W_ij,
// over its fluid and ghost neighbours j, and the forces add up to a force and
// a torque about the body's centre of mass (lever arms R b_i from the points'
// body-frame offsets b_i: a periodic axis wraps the points, not the centre).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fluid/kernel_table.hpp"
#include "neighbors/neighbour_list.hpp"
#include "rigid/rigid_body.hpp"
#include "swell/particle_store.hpp"

namespace swell::field {
constexpr const char* body = "body";  // index of the point's body (rigid points)
constexpr const char* body_offset =
    "body_offset";  // position relative to the centre of mass, body frame
constexpr const char* rigid_force = "rigid_force";  // f_i from the fluid (for output)
}  // namespace swell::field

namespace swell {

// Sets each body's fluid_loads from its points (and "rigid_force" per point).
// Reads the rows of rigid points in `neighbours`, and p/rho^2 of every point
// as left by compute_accelerations. `spacing` is the lattice's: a point's
// volume is spacing^n (docs/method.md, 5.2).
void compute_fluid_loads(ParticleStore& particles, const NeighbourList& neighbours,
                         const KernelTable& kernel, const std::vector<double>& p_over_rho2,
                         std::vector<RigidBody>& bodies, const Eigen::Vector3d& gravity,
                         double spacing);

// Rigid points' velocities at t + tau/2 for the continuity equation:
// U(t + tau/2) + R(t) w^(t + tau/2) x (r_i(t) - X(t)), with r_i(t) - X(t) =
// R(t) b_i from the point's body-frame offset (so a body across a periodic
// seam moves as one). Points of a body held at `time` get zero.
void set_half_step_velocities(ParticleStore& particles, const std::vector<RigidBody>& bodies,
                              const std::vector<Eigen::Matrix3d>& orientation_before, double time);

// Rigid points to t + tau: r_i = X + R b_i, u_i = U + omega x (r_i - X).
// Points of a body held at `time` stay where they are, at rest.
void move_rigid_points(ParticleStore& particles, const std::vector<RigidBody>& bodies, double time);

}  // namespace swell
