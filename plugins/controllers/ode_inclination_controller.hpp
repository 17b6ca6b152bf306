// The paper's ODE control of the target inclination (eq. 1, plugin type
// "ode_inclination"):
//   theta' = a (Z - Z~) + b (V - V~) + c (theta - theta~)
// with a, b, c placing the poles of the linearised model (eq. 2-4) at the
// chosen values for the assumed mu (a = 60/mu, b = 47/mu, c = -12 for the
// paper's -3, -4, -5), and the force split
//   T = 0.5 - sigma (theta^ - min(theta, theta_floor)),
// theta^ the observed inclination of the body's z axis in the y-z plane,
// atan2(d_y, d_z) with d = R e_z (positive when the +z end is higher). The
// axes are parameters (`along`, `up`) so that a 2D scene in the x-y plane can
// stand for the paper's y-z plane.
#pragma once

#include "surfer_feet.hpp"

namespace swell::plugins {

class OdeInclinationController final : public Controller {
  public:
    static constexpr const char* type_name = "ode_inclination";
    static constexpr const char* summary =
        "ODE control of the target inclination (paper eq. 1) and the two-feet force split";
    static std::vector<ParameterSpec> parameters();
    OdeInclinationController(const Parameters& p, const PluginContext& context);

    std::vector<PointForce> update(const RigidBodyState& body, double time, double dt) override;
    std::map<std::string, double> report() const override;
    Json save_state() const override;
    void restore_state(const Json& state) override;

    // theta^ of an orientation (body -> space).
    double observed_inclination(const Eigen::Matrix3d& orientation) const;
    double a() const { return a_; }
    double b() const { return b_; }
    double c() const { return c_; }
    // For controllers built on this one (integral_inclination,
    // lag_compensated_inclination): the gains given outright instead of from
    // mu and the poles, a fourth gain d on the observed inclination (a term
    // d (theta^ - theta~) in theta's ODE, for a design that knows theta^
    // lags theta), and theta~ moved while it runs. The type ode_inclination
    // itself never calls them.
    void set_gains(double a, double b, double c, double d = 0) { a_ = a, b_ = b, c_ = c, d_ = d; }
    void set_target_theta(double theta) { target_theta_ = theta; }
    double target_theta() const { return target_theta_; }
    double target_z() const { return target_z_; }

  private:
    SurferFeet feet_;
    double a_, b_, c_, d_ = 0;
    double target_z_, target_v_, target_theta_, sigma_, theta_floor_;
    bool clamp_;
    int along_, up_;  // axes: Z = X[along]; theta^ from the body's axis `along` towards `up`
    // State: the target inclination theta, from its ODE.
    bool started_ = false;
    double theta_ = 0;
    // Last values, for the body's series.
    double last_observed_ = 0, last_share_ = 0.5, last_z_ = 0, last_v_ = 0;
};

}  // namespace swell::plugins
