// The fluid's rates: the weakly compressible Euler equations in the paper's
// anti-symmetrised form (docs/method.md, section 1.3), summed over neighbours of every
// kind. Two passes, because the time integrator (leapfrog.hpp) needs the
// accelerations before it can give the continuity equation its velocities.
// Both read the step's neighbour list (neighbors/neighbour_list.hpp).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "fluid/kernel_table.hpp"
#include "neighbors/neighbour_list.hpp"
#include "swell/equation_of_state.hpp"
#include "swell/particle_store.hpp"

namespace swell {

// Sets "pressure" for every point from "density" through the equation of state.
// (Rigid and ghost points hold rho0, so their pressure is p(rho0) = 0.)
void update_pressure(ParticleStore& particles, const EquationOfState& eos);

// Monaghan's (1992) artificial viscosity: Pi_ij = -alpha c h mu_ij / rho_ij for
// approaching pairs (u_ij . r_ij < 0), mu_ij = u_ij . r_ij / (r^2 + 0.01 h^2),
// rho_ij the mean density. Off (alpha = 0) in the paper's scenes.
//
// And, on its own or beside it, the dissipation of the low-dissipation
// Riemann solver of Zhang, Hu and Adams (2017, "A weakly compressible SPH
// method based on a low-dissipation Riemann solver", J. Comput. Phys. 335):
// the pair's interface pressure P* = (p_i + p_j)/2 + rho_ij beta (U_L - U_R)/2,
// U_L - U_R = -u_ij.r_ij/|r_ij| the speed at which the pair closes (0 when it
// opens), beta = min(eta (U_L - U_R), c0); only the dissipative part is
// added, 2 (P* - (p_i + p_j)/2) / (rho_i rho_j), beside the pressures' own
// p_i/rho_i^2 + p_j/rho_j^2. Quadratic in the closing speed below c0 / eta: it
// acts where points meet fast, hardly in slow flow. Fluid pairs only: wall
// points carry no normal for the wall's own Riemann problem, and along the
// pair line a point sliding over a floor closes on the wall points ahead of
// it (with wall pairs the term held SPHERIC Test 2's front back 0.065 s).
struct ArtificialViscosity {
    double alpha = 0;        // 0 = off: the pair loop then has no viscosity term at all
    double sound_speed = 0;  // c
    double h = 0;            // smoothing length
    double riemann_eta = 0;  // eta of the limiter (Zhang et al.: 3); 0 = off
};

// A density-diffusion term in the continuity equation (delta-SPH), for the
// fluid's rows over their fluid neighbours:
//   drho_i/dt += delta h c0 sum_j 2 (rho_j - rho_i - rho^H_ji) (-F_ij) m_j/rho_j
// (F = W'(r)/r < 0, so density flows from the denser point). Molteni and
// Colagrossi (2009) take rho^H_ji = 0; Fourtakas et al. (2019), as
// DualSPHysics's "DDT2", the hydrostatic density difference, so that a
// fluid at rest under gravity is left alone instead of being diffused
// towards uniform density. Here it is the local one, rho^H_ji =
// k_ij g.(x_j - x_i), k = rho / c^2(rho) the density's hydrostatic gradient
// per unit of gravity at each point's own density, k_ij the pair's mean (so
// that the term still moves density between pairs without making mass):
// Fourtakas's rho0 [(1 + rho0 g z_ji / C_B)^(1/gamma) - 1] is that at
// rho = rho0, to first order; in the hydrostatic tank (0.2 m of water, c^2
// 3% larger at the floor with Tait's gamma = 7) that form put the pressure
// slope 3.0% off, this one 2.5% (the reference scheme: 0.9%;
// docs/decisions.md). Off in the paper's scenes (docs/method.md, section 4).
struct DensityDiffusion {
    enum class Type { None, MolteniColagrossi, Fourtakas };
    Type type = Type::None;  // None: the continuity loop has no diffusion term at all
    double delta = 0;        // the scene's /fluid/density_diffusion_delta
    double h = 0, sound_speed = 0;
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
    // Fourtakas: k = rho / c^2(rho) of every point (the caller's, per step).
    const double* hydrostatic_gradient = nullptr;
};

// The arithmetic of the pair sums (scene: /fluid/precision). Single
// precision gathers twice as many values per instruction and moves half the
// bytes; the state and its integration stay in double either way, and so do
// the sums' results once formed (docs/performance.md measures both).
enum class Precision { Double, Single };

// Float copies of the columns the single-precision pair loops gather from,
// made once per pass and kept between steps.
struct SinglePrecisionCopies {
    std::vector<float> position[3], velocity[3];
    std::vector<float> pressure_over_density2, mass, density, mass_over_density, fluid,
        hydrostatic_gradient;
};

// Per-point factors that every pair loop reads for each neighbour j
// (p_j / rho_j^2, m_j / rho_j): formed once per point, not once per pair, and
// kept between steps so that the time loop does not allocate.
struct PairTerms {
    std::vector<double> pressure_over_density2;
    std::vector<double> mass_over_density;
    std::vector<double> fluid;  // 1 for a fluid point, 0 otherwise (density diffusion's pairs)
    // F(r_ij) = W'(r)/r for every pair of a fluid row, numbered as
    // NeighbourList::first_pair(): the forces pass evaluates the kernel, and
    // continuity, over the same pairs at the same positions, reads it back
    // (the kernel table's two gathers and a square root per pair, once).
    std::vector<double> gradient_factor;
    // The same in single precision, and the copies of that precision's loops.
    std::vector<float> gradient_factor_single;
    SinglePrecisionCopies single;
    Precision precision = Precision::Double;  // of this step's forces pass
    // Asked by the caller of pass 1: max_ij u_ij.r_ij / (r_ij^2 + eta^2),
    // eta^2 = 0.01 h^2, over the fluid rows (positive for separating pairs;
    // 0 when none separate), the viscous term of DualSPHysics's CFL step.
    // Measured only when asked, so that a fixed step does not pay for it.
    bool measure_separation_rate = false;
    double separation_rate = 0;
};

// Pass 1, for every fluid point i:
//   du_i/dt = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij + g
// from "position", "density", "pressure" (and "velocity" for Pi); other kinds
// get a = 0. Leaves p/rho^2 of every point in terms (body loads read it), in
// double whatever the precision of the sums.
void compute_accelerations(ParticleStore& particles, const NeighbourList& neighbours,
                           const KernelTable& kernel, const Eigen::Vector3d& gravity,
                           const ArtificialViscosity& viscosity, PairTerms& terms,
                           Precision precision = Precision::Double);

// Pass 2 (after pass 1 of the same step, whose F(r) it reads from terms, in
// pass 1's precision),
// for every fluid and wall point i:
//   drho_i/dt = rho_i sum_j m_j/rho_j (u_i - u_j) . grad_i W_ij
// with u the velocities in "velocity_half". Wall points get a density rate too
// (their pressure then holds the fluid back: dynamic boundary conditions).
// With walls_by_continuity false, walls keep their density (rate 0). The
// fluid's rates gain `diffusion` when it is on.
void compute_density_rates(ParticleStore& particles, const NeighbourList& neighbours,
                           const KernelTable& kernel, bool walls_by_continuity, PairTerms& terms,
                           const DensityDiffusion& diffusion = {});

}  // namespace swell
