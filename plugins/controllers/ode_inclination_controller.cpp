#include "ode_inclination_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swell::plugins {

std::vector<ParameterSpec> OdeInclinationController::parameters() {
    std::vector<ParameterSpec> p = {
        number("mu").default_value(5.0).unit_of("m/s^2").describe(
            "the assumed mu of the linearised model dV/dt = -mu theta - mu0; its sign is the "
            "sign of the flow's response to a tilt (docs/method.md, section 10: verify it in an "
            "open-loop run), zero is refused"),
        number_list("poles").optional().describe(
            "three real closed-loop poles [1/s] to place; default -3, -4, -5 (a = 60/mu, b = "
            "47/mu, c = -12)"),
        number("target_z")
            .default_value(-0.4)
            .unit_of("m")
            .describe("Z~, the position to hold along z"),
        number("target_velocity")
            .default_value(0.0)
            .unit_of("m/s")
            .describe("V~ (0 in the wave's frame)"),
        number("target_theta")
            .default_value(-0.07)
            .unit_of("rad")
            .describe("theta~, the target inclination"),
        number("sigma").default_value(10.0).unit_of("1/rad").describe("gain of the force split"),
        number("theta_floor")
            .default_value(-0.05)
            .unit_of("rad")
            .describe("T uses min(theta, theta_floor), as in the paper"),
        boolean("clamp").default_value(false).describe("clamp T to [0, 1] (the paper does not)"),
        number("initial_theta")
            .optional()
            .unit_of("rad")
            .describe("theta at the first step; default: the observed inclination then"),
        choice("along", {"x", "y", "z"})
            .default_value("z")
            .describe("the axis of Z and V, and the body axis that lies along it when level "
                      "(the paper: z; a 2D scene in the x-y plane: x)"),
        choice("up", {"x", "y", "z"})
            .default_value("y")
            .describe("the axis theta^ is measured towards: theta^ = atan2(d.up, d.along) with "
                      "d the body's long axis in space"),
    };
    SurferFeet::declare(p);
    return p;
}

OdeInclinationController::OdeInclinationController(const Parameters& p,
                                                   const PluginContext& context)
    : feet_(p, context),
      target_z_(p.number("target_z")),
      target_v_(p.number("target_velocity")),
      target_theta_(p.number("target_theta")),
      sigma_(p.number("sigma")),
      theta_floor_(p.number("theta_floor")),
      clamp_(p.boolean("clamp")),
      along_(p.string("along")[0] - 'x'),
      up_(p.string("up")[0] - 'x') {
    if (along_ == up_)
        throw std::invalid_argument("'along' and 'up' must be different axes");
    if (context.dimension == 2 && (along_ == 2 || up_ == 2))
        throw std::invalid_argument("a 2D scene has no z axis: use along \"x\", up \"y\"");
    const double mu = p.number("mu");
    if (mu == 0)
        throw std::invalid_argument("mu must not be 0 (the gains are 60/mu and 47/mu)");
    std::vector<double> poles = {-3.0, -4.0, -5.0};
    if (p.has("poles")) {
        poles = p.numbers("poles");
        if (poles.size() != 3)
            throw std::invalid_argument("'poles' needs exactly three values");
    }
    // -(l - p1)(l - p2)(l - p3) = -l^3 + c l^2 - b mu l - a mu  (eq. 3)
    const double s1 = poles[0] + poles[1] + poles[2];
    const double s2 = poles[0] * poles[1] + poles[0] * poles[2] + poles[1] * poles[2];
    const double s3 = poles[0] * poles[1] * poles[2];
    c_ = s1;
    b_ = s2 / mu;
    a_ = -s3 / mu;
    if (p.has("initial_theta")) {
        theta_ = p.number("initial_theta");
        started_ = true;
    }
}

double OdeInclinationController::observed_inclination(const Eigen::Matrix3d& orientation) const {
    const Eigen::Vector3d d = orientation.col(along_);
    return std::atan2(d[up_], d[along_]);
}

std::vector<PointForce> OdeInclinationController::update(const RigidBodyState& body, double,
                                                         double dt) {
    last_observed_ = observed_inclination(body.orientation);
    last_z_ = body.position[along_];
    last_v_ = body.velocity[along_];
    if (!started_) {
        theta_ = last_observed_;
        started_ = true;
    }
    double share = 0.5 - sigma_ * (last_observed_ - std::min(theta_, theta_floor_));
    if (clamp_)
        share = std::clamp(share, 0.0, 1.0);
    last_share_ = share;
    // Advance theta over the step with Z and V frozen: the ODE is then linear
    // in theta and has the exact solution theta* + (theta - theta*) e^{c dt}.
    double forcing = a_ * (last_z_ - target_z_) + b_ * (last_v_ - target_v_);
    if (d_ != 0)
        forcing += d_ * (last_observed_ - target_theta_);
    if (c_ != 0) {
        const double fixed_point = target_theta_ - forcing / c_;
        theta_ = fixed_point + (theta_ - fixed_point) * std::exp(c_ * dt);
    } else {
        theta_ += forcing * dt;
    }
    return feet_.forces(share);
}

std::map<std::string, double> OdeInclinationController::report() const {
    return {{"theta_hat", last_observed_},
            {"theta", theta_},
            {"T", last_share_},
            {"F_c1", last_share_ * feet_.weight},
            {"F_c2", (1 - last_share_) * feet_.weight},
            {"Z", last_z_},
            {"V", last_v_},
            {"tracking_error", last_z_ - target_z_}};
}

Json OdeInclinationController::save_state() const {
    return {{"started", started_}, {"theta", theta_}};
}

void OdeInclinationController::restore_state(const Json& state) {
    started_ = state.at("started").get<bool>();
    theta_ = state.at("theta").get<double>();
}

}  // namespace swell::plugins
