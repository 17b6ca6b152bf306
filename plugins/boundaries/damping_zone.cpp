#include "damping_zone.hpp"

#include <cmath>
#include <stdexcept>

#include "domain_face.hpp"

namespace swell::plugins {

std::vector<ParameterSpec> DampingZone::parameters() {
    return {
        vector("min").unit_of("m").describe("the zone's lower corner"),
        vector("max").unit_of("m").describe("the zone's upper corner"),
        choice("direction", {"x+", "x-", "y+", "y-", "z+", "z-"})
            .default_value("x+")
            .describe("the way the damping grows: \"x+\" from the zone's min x (none) to its "
                      "max x (full)"),
        number("strength")
            .default_value(10.0)
            .greater_than(0.0)
            .unit_of("1/s")
            .describe(
                "the relaxation rate at the zone's far end; about 2 pi / period damps a wave over "
                "a zone a wavelength long"),
    };
}

DampingZone::DampingZone(const Parameters& p, const PluginContext& context)
    : min_(p.vector3("min")), max_(p.vector3("max")), strength_(p.number("strength")) {
    require_fluid(context, type_name);
    const std::string direction = p.string("direction");
    axis_ = direction[0] - 'x';
    towards_max_ = direction[1] == '+';
    if (axis_ >= context.dimension)
        throw std::invalid_argument("direction " + direction + " does not exist in 2D");
    for (int d = 0; d < context.dimension; ++d)
        if (!(min_[d] < max_[d]))
            throw std::invalid_argument(
                "expected min < max along every axis, found min[" + std::to_string(d) +
                "] = " + nlohmann::json(min_[d]).dump() + " and max[" + std::to_string(d) +
                "] = " + nlohmann::json(max_[d]).dump());
}

void DampingZone::after_integration(StepContext& c) {
    ParticleStore& particles = c.particles;
    const int dim = particles.dimension();
    const ConstVectorColumns x = std::as_const(particles).vector(field::position);
    VectorColumns u = particles.vector(field::velocity);
    VectorColumns u_half = particles.vector(field::velocity_half);
    const Kind* kind = particles.kind();
    const double length = max_[axis_] - min_[axis_];
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (kind[i] != Kind::Fluid)
            continue;
        bool inside = true;
        for (int d = 0; d < dim; ++d)
            inside = inside && x.c[d][i] >= min_[d] && x.c[d][i] <= max_[d];
        if (!inside)
            continue;
        const double s = towards_max_ ? (x.c[axis_][i] - min_[axis_]) / length
                                      : (max_[axis_] - x.c[axis_][i]) / length;
        const double factor = std::exp(-strength_ * s * s * c.dt);
        for (int d = 0; d < dim; ++d) {
            u.c[d][i] *= factor;
            u_half.c[d][i] *= factor;
        }
    }
}

}  // namespace swell::plugins
