#include "omelyan_leapfrog_integrator.hpp"

#include <algorithm>
#include <climits>
#include <stdexcept>

#include "rigid_body_equations.hpp"

namespace swell::plugins {

std::vector<ParameterSpec> OmelyanLeapfrogIntegrator::parameters() {
    return {
        number("tolerance")
            .default_value(1e-12)
            .greater_than(0)
            .describe(
                "the fixed-point iteration for the half-step angular velocity w stops when the "
                "largest change of a component between iterations is below "
                "tolerance * (1 rad/s + the norm of w)"),
        integer("max_iterations")
            .default_value(50)
            .at_least(1)
            .describe("iteration limit; a step that reaches it is reported as not converged (3-5 "
                      "iterations are typical)"),
    };
}

OmelyanLeapfrogIntegrator::OmelyanLeapfrogIntegrator(const Parameters& p,
                                                     const PluginContext& /*context*/)
    : tolerance_(p.number("tolerance")),
      max_iterations_(
          static_cast<int>(std::clamp<long long>(p.integer("max_iterations"), 1, INT_MAX))) {
    if (!(tolerance_ > 0))
        throw std::invalid_argument("tolerance must be positive");
}

RigidStepReport OmelyanLeapfrogIntegrator::step(RigidBodyState& state, const RigidLoads& loads,
                                                double dt, bool first) {
    rigid::check_step(state, dt);
    const double tau = dt;
    const Eigen::Vector3d& J = state.principal_inertia;
    const Eigen::Matrix3d R = state.orientation;  // R(t)

    // Centre of mass: leapfrog (paper eqs. 8-10 with A = F / M).
    const Eigen::Vector3d A = loads.force / state.mass;
    if (first)
        state.velocity_half = state.velocity - 0.5 * tau * A;  // U(-tau/2), eq. 11
    state.velocity_half += tau * A;                            // U(t + tau/2)
    state.position += tau * state.velocity_half;               // X(t + tau)
    state.velocity = state.velocity_half + 0.5 * tau * A;      // U(t + tau)

    // Rotation. Torque in the body frame at t: K^ = R(t)^T K(t).
    const Eigen::Vector3d K = R.transpose() * loads.torque;
    if (first) {
        // w^(-tau/2) = w^(0) - tau/2 dw/dt(0), with w^(0) = R(0)^T omega(0).
        const Eigen::Vector3d w0 = R.transpose() * state.angular_velocity;
        state.angular_velocity_body_half = w0 - 0.5 * tau * rigid::euler_rate(J, w0, K);
    }
    const Eigen::Vector3d w_old = state.angular_velocity_body_half;  // w^(t - tau/2)

    // Omelyan: w_a(t + tau/2) = w_a(t - tau/2) + tau/J_a (K^_a + <w_b w_c> (J_b - J_c)),
    // <w_b w_c> = (w_b(t - tau/2) w_c(t - tau/2) + w_b(t + tau/2) w_c(t + tau/2)) / 2,
    // solved by iterating from w^(0)(t + tau/2) = w(t - tau/2). Each iteration
    // uses the previous iterate for all three components (Jacobi form); the map
    // contracts by about tau |w| max|J_b - J_c| / (2 J_a) per iteration.
    const Eigen::Vector3d old_products(w_old.y() * w_old.z(), w_old.z() * w_old.x(),
                                       w_old.x() * w_old.y());
    const Eigen::Vector3d coupling(J.y() - J.z(), J.z() - J.x(), J.x() - J.y());
    const Eigen::Vector3d tau_over_J = Eigen::Vector3d::Constant(tau).cwiseQuotient(J);
    RigidStepReport report;
    report.converged = false;
    Eigen::Vector3d w = w_old;
    while (report.iterations < max_iterations_) {
        const Eigen::Vector3d products(w.y() * w.z(), w.z() * w.x(), w.x() * w.y());
        const Eigen::Vector3d mean_products = 0.5 * (old_products + products);
        const Eigen::Vector3d next =
            w_old + tau_over_J.cwiseProduct(K + coupling.cwiseProduct(mean_products));
        const double change = (next - w).cwiseAbs().maxCoeff();
        w = next;
        ++report.iterations;
        if (change < tolerance_ * (1.0 + w.norm())) {
            report.converged = true;
            break;
        }
    }
    state.angular_velocity_body_half = w;  // w^(t + tau/2)

    // Orientation: R(t + tau) = R(t) Cay(tau skew(w^(t + tau/2))). This is the
    // paper's Theta with "+ tau W" (docs/method.md, section 5.5: the printed
    // "- tau W" turns a body the wrong way), written in the body frame so that it
    // needs no R(t + tau/2).
    // Cay(.) leaves w^ unchanged, so R(t) w^(t + tau/2) = R(t + tau) w^(t + tau/2):
    // the space-frame half-step angular velocity is the same with either.
    // R + R D with D = Cay - I keeps R orthogonal to rounding over millions of
    // steps (see cayley_increment); no re-orthonormalisation is done or needed.
    state.orientation = R + R * rigid::cayley_increment(tau * w);

    // Full-step angular velocity, for the points' velocities and diagnostics:
    // w^(t + tau) = w^(t + tau/2) + tau/2 dw/dt, with the rate from Euler's
    // equations evaluated at w^(t + tau/2) and the body-frame torque K^(t)
    // (the torque at t + tau is not known yet), as U(t + tau) uses A(t).
    const Eigen::Vector3d w_full = w + 0.5 * tau * rigid::euler_rate(J, w, K);
    state.angular_velocity = state.orientation * w_full;  // omega(t + tau), space
    return report;
}

}  // namespace swell::plugins
