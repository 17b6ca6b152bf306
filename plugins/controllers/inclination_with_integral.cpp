#include "inclination_with_integral.hpp"

namespace swell::plugins {

std::vector<PointForce> InclinationWithIntegral::update(const RigidBodyState& body, double time,
                                                        double dt) {
    std::vector<PointForce> forces = inner_.update(body, time, dt);
    // The error of this step moves theta~ for the next: the inner ODE has
    // already used this step's theta~.
    inner_.set_target_theta(
        integrator_.advance(inner_.target_theta(), inner_.report().at("tracking_error"), dt));
    return forces;
}

std::map<std::string, double> InclinationWithIntegral::report() const {
    std::map<std::string, double> r = inner_.report();
    r["target_theta"] = inner_.target_theta();
    return r;
}

Json InclinationWithIntegral::save_state() const {
    return {{"inner", inner_.save_state()},
            {"target_theta", inner_.target_theta()},
            {"controlled_time", integrator_.controlled_time()}};
}

void InclinationWithIntegral::restore_state(const Json& state) {
    inner_.restore_state(state.at("inner"));
    inner_.set_target_theta(state.at("target_theta").get<double>());
    integrator_.set_controlled_time(state.at("controlled_time").get<double>());
}

}  // namespace swell::plugins
