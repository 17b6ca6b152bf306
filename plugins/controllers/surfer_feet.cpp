#include "surfer_feet.hpp"

#include <stdexcept>

namespace swell::plugins {

void SurferFeet::declare(std::vector<ParameterSpec>& parameters) {
    parameters.push_back(number("weight").default_value(10.0).at_least(0).unit_of("N").describe(
        "W, the surfer's weight, split between the two contact points"));
    parameters.push_back(
        vector("contact_1")
            .with_length(3)
            .default_value(Json::array({0.0, -0.03, -0.4}))
            .unit_of("m")
            .describe("r_c1: first contact point from the centre of mass, body frame"));
    parameters.push_back(
        vector("contact_2")
            .with_length(3)
            .default_value(Json::array({0.0, -0.03, 0.4}))
            .unit_of("m")
            .describe("r_c2: second contact point from the centre of mass, body frame"));
    parameters.push_back(
        vector("direction")
            .with_length(3)
            .optional()
            .describe(
                "direction of the contact forces (normalised); default: the scene's gravity"));
}

SurferFeet::SurferFeet(const Parameters& p, const PluginContext& context)
    : weight(p.number("weight")), first(p.vector3("contact_1")), second(p.vector3("contact_2")) {
    const Eigen::Vector3d d = p.has("direction") ? p.vector3("direction") : context.gravity;
    if (d.norm() == 0)
        throw std::invalid_argument(
            "the force direction is zero: give 'direction' or a non-zero /gravity");
    direction = d.normalized();
}

std::vector<PointForce> SurferFeet::forces(double share) const {
    return {PointForce{first, share * weight * direction},
            PointForce{second, (1.0 - share) * weight * direction}};
}

}  // namespace swell::plugins
