#include "quaternion_runge_kutta_integrator.hpp"

#include <Eigen/Geometry>

#include "rigid_body_equations.hpp"

namespace swell::plugins {

namespace {

// Quaternions as (s, x, y, z): s the scalar part.
using Quaternion = Eigen::Vector4d;

// R(q) for q = (s, v): [(s^2 - v.v) I + 2 v v^T + 2 s skew(v)] / |q|^2. Dividing
// by |q|^2, although q is normalised, removes the rounding of |q| from R's
// orthogonality: without it the energy of a torque-free top drifts by 2 eps
// per step (measured 3.5e-11 per 78000 steps), with it by 1/20 of that.
Eigen::Matrix3d rotation_of(const Quaternion& q) {
    const double s = q(0);
    const Eigen::Vector3d v = q.tail<3>();
    const double v2 = v.squaredNorm();
    return ((s * s - v2) * Eigen::Matrix3d::Identity() + 2.0 * (v * v.transpose()) +
            2.0 * s * rigid::skew(v)) /
           (s * s + v2);
}

Quaternion quaternion_of(const Eigen::Matrix3d& r) {
    const Eigen::Quaterniond q(r);  // Shepperd's method: robust for every rotation
    return Quaternion(q.w(), q.x(), q.y(), q.z());
}

// The ODE's state and its rates.
struct Motion {
    Eigen::Vector3d x, u;
    Quaternion q;
    Eigen::Vector3d w;
};

Motion operator+(const Motion& a, const Motion& b) {
    return {a.x + b.x, a.u + b.u, a.q + b.q, a.w + b.w};
}
Motion operator*(double c, const Motion& a) {
    return {c * a.x, c * a.u, c * a.q, c * a.w};
}

struct Rates {
    const Eigen::Vector3d& inertia;
    Eigen::Vector3d acceleration;  // F / M, space
    Eigen::Vector3d torque;        // K, space, constant over the step

    Motion operator()(const Motion& m) const {
        // dq/dt = q (0, w^) / 2 = (-v.w^, s w^ + v x w^) / 2 with q = (s, v).
        const Eigen::Vector3d v = m.q.tail<3>();
        Quaternion dq;
        dq(0) = -0.5 * v.dot(m.w);
        dq.tail<3>() = 0.5 * (m.q(0) * m.w + v.cross(m.w));
        // The stage's quaternion is not exactly unit; rotation_of divides by |q|^2.
        const Eigen::Matrix3d r = rotation_of(m.q);
        return {m.u, acceleration, dq, rigid::euler_rate(inertia, m.w, r.transpose() * torque)};
    }
};

}  // namespace

std::vector<ParameterSpec> QuaternionRungeKuttaIntegrator::parameters() {
    return {};
}

QuaternionRungeKuttaIntegrator::QuaternionRungeKuttaIntegrator(const Parameters& /*parameters*/,
                                                               const PluginContext& /*context*/) {}

RigidStepReport QuaternionRungeKuttaIntegrator::step(RigidBodyState& state, const RigidLoads& loads,
                                                     double dt,
                                                     bool /*first: needs no half-step start*/) {
    rigid::check_step(state, dt);

    const Rates f{state.principal_inertia, loads.force / state.mass, loads.torque};
    const Motion y0{state.position, state.velocity, quaternion_of(state.orientation),
                    state.orientation.transpose() * state.angular_velocity};

    const Motion k1 = f(y0);
    const Motion k2 = f(y0 + (0.5 * dt) * k1);
    const Motion k3 = f(y0 + (0.5 * dt) * k2);
    const Motion k4 = f(y0 + dt * k3);
    Motion y1 = y0 + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    y1.q.normalize();

    state.position = y1.x;
    state.velocity = y1.u;
    state.orientation = rotation_of(y1.q);
    state.angular_velocity = state.orientation * y1.w;
    // Half-step values for the core's continuity equation: U(t + tau/2) is exact
    // for constant A; w^(t + tau/2) from the cubic Hermite interpolant through
    // (w^, dw^/dt) at both ends, accurate to O(tau^4).
    state.velocity_half = y0.u + (0.5 * dt) * f.acceleration;
    const Eigen::Vector3d rate_end = f(y1).w;
    state.angular_velocity_body_half = 0.5 * (y0.w + y1.w) + (dt / 8.0) * (k1.w - rate_end);
    return {};
}

}  // namespace swell::plugins
