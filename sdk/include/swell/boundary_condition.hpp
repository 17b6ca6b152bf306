// Category "boundary": anything that adds, removes, re-labels or drives points
// at the edges of the domain (periodic axes, inflow layers, free outflow, ...).
//
// A boundary condition is called a fixed number of times per step, on the
// whole store; it never sees single particle pairs.
#pragma once

#include "swell/domain.hpp"
#include "swell/plugin_object.hpp"
#include "swell/step_context.hpp"

namespace swell {

class BoundaryCondition : public PluginObject {
  public:
    static constexpr const char* category_name = "boundary";
    ~BoundaryCondition() override;

    // Once, before the first step, after the scene's points exist. May change
    // the domain (e.g. mark an axis periodic), declare fields and add points.
    virtual void setup(ParticleStore& /*particles*/, Domain& /*domain*/) {}
    // Every step, before neighbour search and forces (spawn, convert, remove points).
    virtual void before_forces(StepContext& /*context*/) {}
    // Every step, after positions were advanced (wrap positions, freeze values).
    virtual void after_integration(StepContext& /*context*/) {}
    // True when this condition lets points leave the domain on purpose; the
    // core's "points left a closed domain" check is then left to it.
    virtual bool opens_domain() const { return false; }
};

}  // namespace swell
