#include "drain_boundary.hpp"

#include <stdexcept>

namespace swell::plugins {

std::vector<ParameterSpec> DrainBoundary::parameters() {
    return {
        vector("min").unit_of("m").describe("the box's lower corner"),
        vector("max").unit_of("m").describe("the box's upper corner"),
    };
}

DrainBoundary::DrainBoundary(const Parameters& p, const PluginContext& context)
    : min_(p.vector3("min")), max_(p.vector3("max")), code_(ghost_source_code(context.pointer)) {
    require_fluid(context, type_name);
    for (int d = 0; d < context.dimension; ++d)
        if (!(min_[d] < max_[d]))
            throw std::invalid_argument(
                "expected min < max along every axis, found min[" + std::to_string(d) +
                "] = " + nlohmann::json(min_[d]).dump() + " and max[" + std::to_string(d) +
                "] = " + nlohmann::json(max_[d]).dump());
}

void DrainBoundary::setup(ParticleStore& particles, Domain&) {
    declare_ghost_source(particles);
}

void DrainBoundary::before_forces(StepContext& c) {
    ParticleStore& particles = c.particles;
    const int dim = particles.dimension();
    const ConstVectorColumns x = std::as_const(particles).vector(field::position);
    double* source = particles.scalar(ghost_source);
    Kind* kind = particles.kind();
    std::int64_t drained = 0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (kind[i] != Kind::Fluid)
            continue;
        bool inside = true;
        for (int d = 0; d < dim; ++d)
            inside = inside && x.c[d][i] >= min_[d] && x.c[d][i] <= max_[d];
        if (!inside)
            continue;
        // Out through a ghost, as every point that leaves (the core's point balance).
        kind[i] = Kind::Ghost;
        source[i] = -code_;
        ++drained;
    }
    if (drained == 0)
        return;
    c.ledger.to_ghost += drained;
    c.ledger.removed += static_cast<std::int64_t>(
        particles.remove_if([&](std::size_t i) { return source[i] == -code_; }));
}

}  // namespace swell::plugins
