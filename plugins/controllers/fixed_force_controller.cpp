#include "fixed_force_controller.hpp"

namespace swell::plugins {

std::vector<ParameterSpec> FixedForceController::parameters() {
    std::vector<ParameterSpec> p = {
        number("T").default_value(0.5).describe("share of the weight on the first contact point"),
    };
    SurferFeet::declare(p);
    return p;
}

FixedForceController::FixedForceController(const Parameters& p, const PluginContext& context)
    : feet_(p, context), share_(p.number("T")) {}

std::vector<PointForce> FixedForceController::update(const RigidBodyState&, double, double) {
    return feet_.forces(share_);
}

std::map<std::string, double> FixedForceController::report() const {
    return {{"T", share_}, {"F_c1", share_ * feet_.weight}, {"F_c2", (1 - share_) * feet_.weight}};
}

}  // namespace swell::plugins
