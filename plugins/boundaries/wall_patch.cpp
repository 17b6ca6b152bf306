#include "wall_patch.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swell::plugins {

std::vector<ParameterSpec> WallPatch::parameters() {
    std::vector<ParameterSpec> p = DomainFace::rectangle_parameters("the wall");
    std::vector<ParameterSpec> own = {
        vector("velocity")
            .default_value(0.0)
            .unit_of("m/s")
            .describe(
                "prescribed velocity the wall points carry in the SPH sums; they do not move"),
        integer("layers").default_value(0).at_least(0.0).describe(
            "rows of wall points behind the face; 0: enough to cover the kernel's support"),
    };
    p.insert(p.end(), own.begin(), own.end());
    return p;
}

WallPatch::WallPatch(const Parameters& p, const PluginContext& context)
    : face_(DomainFace::of(p, context, type_name)),
      velocity_(p.vector3("velocity")),
      density_(context.rest_density),
      mass_(context.rest_density * std::pow(context.spacing, context.dimension)),
      spacing_(context.spacing),
      layers_(static_cast<int>(p.integer("layers"))),
      name_(context.pointer.substr(1)) {
    std::replace(name_.begin(), name_.end(), '/', '_');  // "/boundaries/2" -> "boundaries_2"
    if (layers_ == 0)
        layers_ = static_cast<int>(std::ceil(2.0 * context.smoothing_length / spacing_ - 1e-9));
    patch_.emplace(face_, p.vector3("min"), p.vector3("max"), spacing_, context.dimension);
}

void WallPatch::setup(ParticleStore& particles, Domain& domain) {
    patch_->check_on(domain);
    domain.walls.push_back(patch_->solid(domain, layers_ * spacing_, name_));
    particles.check_room_for(patch_->points_in(layers_));
    for (int k = 0; k < layers_; ++k)
        add_points(particles, patch_->row(domain, (k + 0.5) * spacing_), Kind::Wall, velocity_,
                   density_, mass_);
}

}  // namespace swell::plugins
