// Category "kernel": the SPH smoothing function psi.
//
// The core never calls a kernel per particle pair. At set-up it samples
// value() and derivative() into a table over [0, support()] and evaluates the
// table inline in its loops, so a kernel costs the same whatever plugin it
// comes from. A kernel is built for one dimension (PluginContext::dimension)
// and includes its normalisation: psi_h(r) = h^-n * value(|r| / h).
#pragma once

#include "swell/plugin_object.hpp"

namespace swell {

class Kernel : public PluginObject {
  public:
    static constexpr const char* category_name = "kernel";
    ~Kernel() override;

    // Radius of the support in units of h (2 for the cubic spline).
    virtual double support() const = 0;
    // psi(q), q = |r|/h >= 0, normalised so that its integral over R^n is 1.
    virtual double value(double q) const = 0;
    // d psi / d q.
    virtual double derivative(double q) const = 0;
};

}  // namespace swell
