// Wall points that push back as hard as the fluid presses: the generalised
// wall boundary condition of Adami, Hu and Adams (2012, J. Comput. Phys. 231,
// "A generalized wall boundary condition for smoothed particle
// hydrodynamics"), eq. (27), without its viscous part (the fluid here is
// inviscid). Each wall point w takes the pressure the fluid around it would
// have there:
//   p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf
// over its fluid neighbours f, i.e. the Shepard mean of their pressure plus
// the hydrostatic step from them to the wall, and the density the equation of
// state gives that pressure. The walls never move (their prescribed velocity
// only enters the sums), so a_w = 0.
//
// Why: a wall at rest density has p = 0 and holds the fluid back only by the
// fluid's own pressure, half the pressure gradient a fluid neighbour would
// give: the surfing channel's floor let 2.7 points a step through
// (docs/method.md, sections 3.2 and 10). Dynamic walls (density by continuity)
// feel only compression they took part in and drift under a sliding flow. This is what
// SPHinXsys and PySPH use for walls.
//
// The pressure is kept at or above zero unless the scene allows tension
// (/fluid/wall_tension): a wall under tension can pull the fluid at a free
// surface into itself (the inviscid floating box, docs/decisions.md), but a
// wall that cannot pull lets water that rebounds from an impact tear off it
// (SPHERIC Test 2, docs/results/validation.md).
#pragma once

#include <Eigen/Core>

#include "fluid/equation_of_state_table.hpp"
#include "fluid/kernel_table.hpp"
#include "neighbors/neighbour_list.hpp"
#include "swell/particle_store.hpp"

namespace swell {

class ExtrapolatedWallPressure {
  public:
    ExtrapolatedWallPressure() = default;
    explicit ExtrapolatedWallPressure(const EquationOfStateTable& eos, bool tension = false)
        : eos_(&eos), tension_(tension) {}

    // Sets "pressure" and "density" of every wall point from its fluid
    // neighbours; needs the walls' rows in the neighbour list.
    void apply(ParticleStore& particles, const NeighbourList& neighbours, const KernelTable& kernel,
               const Eigen::Vector3d& gravity) const;

  private:
    const EquationOfStateTable* eos_ = nullptr;  // the fluid model's, which outlives this
    bool tension_ = false;
};

}  // namespace swell
