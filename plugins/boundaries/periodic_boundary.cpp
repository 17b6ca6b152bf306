#include "periodic_boundary.hpp"

#include <cmath>
#include <stdexcept>

namespace swell::plugins {

std::vector<ParameterSpec> PeriodicBoundary::parameters() {
    return {
        boolean("x").default_value(false).describe("wrap along x"),
        boolean("y").default_value(false).describe("wrap along y"),
        boolean("z").default_value(false).describe("wrap along z (3D only)"),
    };
}

PeriodicBoundary::PeriodicBoundary(const Parameters& p, const PluginContext& context)
    : axes_{p.boolean("x"), p.boolean("y"), p.boolean("z")} {
    if (context.dimension == 2 && axes_[2])
        throw std::invalid_argument("z cannot be periodic in a 2D scene");
    if (!axes_[0] && !axes_[1] && !axes_[2])
        throw std::invalid_argument("no axis is periodic; set x, y or z to true");
}

void PeriodicBoundary::setup(ParticleStore&, Domain& domain) {
    for (int d = 0; d < domain.dimension; ++d)
        if (axes_[d])
            domain.periodic[d] = true;
}

void PeriodicBoundary::after_integration(StepContext& context) {
    ParticleStore& particles = context.particles;
    VectorColumns x = particles.vector("position");
    const std::size_t n = particles.size();
    for (int d = 0; d < particles.dimension(); ++d) {
        if (!axes_[d])
            continue;
        const double lo = context.domain.min[d], length = context.domain.length(d);
        double* xd = x.c[d];
        for (std::size_t i = 0; i < n; ++i) {
            if (xd[i] < lo || xd[i] >= lo + length)
                xd[i] -= length * std::floor((xd[i] - lo) / length);
        }
    }
}

}  // namespace swell::plugins
