#include "inflow_boundary.hpp"

#include <cmath>
#include <stdexcept>

namespace swell::plugins {

std::vector<ParameterSpec> InflowBoundary::parameters() {
    std::vector<ParameterSpec> p = DomainFace::rectangle_parameters("the inflow");
    std::vector<ParameterSpec> own = {
        vector("velocity")
            .unit_of("m/s")
            .describe("velocity of the ghost layer and of the fluid it feeds; must point into the "
                      "domain"),
        number("density").unit_of("kg/m^3").greater_than(0.0).describe(
            "density of the ghost layer (the paper: the rest density)"),
        integer("layers").default_value(0).at_least(0.0).describe(
            "rows of ghosts behind the face; 0: enough that the layer, one spacing thinner "
            "than at the start, still covers the kernel's support"),
    };
    p.insert(p.end(), own.begin(), own.end());
    return p;
}

InflowBoundary::InflowBoundary(const Parameters& p, const PluginContext& context)
    : face_(DomainFace::of(p, context, type_name)),
      velocity_(p.vector3("velocity")),
      density_(p.number("density")),
      mass_(context.rest_density * std::pow(context.spacing, context.dimension)),
      spacing_(context.spacing),
      code_(ghost_source_code(context.pointer)),
      layers_(static_cast<int>(p.integer("layers"))) {
    if (velocity_[face_.axis] * face_.inward <= 0)
        throw std::invalid_argument("the velocity must point into the domain through face " +
                                    p.string("face") + ", found component " +
                                    Json(velocity_[face_.axis]).dump() + " along its normal");
    if (layers_ == 0)
        layers_ = static_cast<int>(std::ceil(2.0 * context.smoothing_length / spacing_ - 1e-9)) + 1;
    patch_.emplace(face_, p.vector3("min"), p.vector3("max"), spacing_, context.dimension);
}

void InflowBoundary::setup(ParticleStore& particles, Domain& domain) {
    patch_->check_on(domain);
    declare_ghost_source(particles);
    particles.check_room_for(patch_->points_in(layers_));
    for (int k = 0; k < layers_; ++k) {
        const std::size_t first = add_points(particles, patch_->row(domain, (k + 0.5) * spacing_),
                                             Kind::Ghost, velocity_, density_, mass_);
        double* source = particles.scalar(ghost_source);
        for (std::size_t i = first; i < particles.size(); ++i)
            source[i] = code_;
    }
    rear_depth_ = (layers_ - 0.5) * spacing_;
}

void InflowBoundary::before_forces(StepContext& c) {
    ParticleStore& particles = c.particles;
    // Refill at the back: rows stay one spacing apart, the last never deeper than at the start.
    const double deepest = (layers_ - 0.5) * spacing_ * (1 + 1e-9);
    while (rear_depth_ + spacing_ <= deepest) {
        rear_depth_ += spacing_;
        const std::size_t first = add_points(particles, patch_->row(c.domain, rear_depth_),
                                             Kind::Ghost, velocity_, density_, mass_);
        double* source = particles.scalar(ghost_source);
        for (std::size_t i = first; i < particles.size(); ++i)
            source[i] = code_;
        c.ledger.spawned += static_cast<std::int64_t>(particles.size() - first);
    }
    // Ghosts of this layer that crossed the face are fluid from now on.
    const double* x = particles.vector(field::position).c[face_.axis];
    double* source = particles.scalar(ghost_source);
    Kind* kind = particles.kind();
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (kind[i] == Kind::Ghost && source[i] == code_ && face_.depth(c.domain, x[i]) < 0) {
            kind[i] = Kind::Fluid;
            source[i] = 0;
            ++c.ledger.to_fluid;
        }
    }
}

void InflowBoundary::after_integration(StepContext& c) {
    // The core drifted the ghosts with their velocity; the layer's last row moved with them.
    rear_depth_ -= velocity_[face_.axis] * face_.inward * c.dt;
}

Json InflowBoundary::save_state() const {
    return {{"rear_depth", rear_depth_}};
}

void InflowBoundary::restore_state(const Json& state) {
    rear_depth_ = state.at("rear_depth").get<double>();
}

}  // namespace swell::plugins
