// Phase "fluid rates": density rate and acceleration of the weakly
// compressible Euler equations in the paper's anti-symmetrised form
// (method.md section 1), summed over neighbours of every kind.
#pragma once

#include <Eigen/Core>

#include "fluid/kernel_table.hpp"
#include "neighbors/cell_list.hpp"
#include "swell/equation_of_state.hpp"
#include "swell/particle_store.hpp"

namespace swell {

// Sets "pressure" for every point from "density" (fluid and wall points through
// the equation of state; rigid and ghost points keep p = p(rho0) = 0 by their rho0).
void update_pressure(ParticleStore& particles, const EquationOfState& eos);

// For every fluid and wall point i:
//   drho_i/dt = rho_i sum_j m_j/rho_j (u_i - u_j) . grad_i W_ij
// and for every fluid point i:
//   du_i/dt   = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij + g.
// Wall points get a density rate (their pressure then holds the fluid back, as
// in dynamic boundary conditions) but no acceleration: they do not move.
void compute_fluid_rates(ParticleStore& particles, const CellList& cells, const KernelTable& kernel,
                         const Eigen::Vector3d& gravity);

}  // namespace swell
