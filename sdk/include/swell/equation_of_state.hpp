// Category "eos": pressure as a function of density.
//
// Called once per step on whole arrays (no call per point from the core's
// side), so an implementation should be a plain loop the compiler vectorises.
#pragma once

#include <cstddef>

#include "swell/plugin_object.hpp"

namespace swell {

class EquationOfState : public PluginObject {
  public:
    static constexpr const char* category_name = "eos";
    ~EquationOfState() override;

    // pressure[i] = p(density[i]) for i < n.
    virtual void pressure(const double* density, double* pressure, std::size_t n) const = 0;
    // The (numerical) speed of sound at the reference density [m/s]; the core
    // uses it for the acoustic time-step limit.
    virtual double sound_speed() const = 0;
};

}  // namespace swell
