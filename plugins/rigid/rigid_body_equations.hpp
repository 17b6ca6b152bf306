// Small pieces of rigid-body kinematics shared by the rigid integrators.
#pragma once

#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross(), defined outside Eigen/Core

#include <swell/rigid_integrator.hpp>

namespace swell::plugins::rigid {

// Refuses a body or step the integrators cannot advance (they would make NaN).
inline void check_step(const RigidBodyState& state, double dt) {
    if (!(state.mass > 0))
        throw std::invalid_argument("rigid body mass must be positive, got " +
                                    std::to_string(state.mass));
    if (!(state.principal_inertia.minCoeff() > 0))
        throw std::invalid_argument("rigid body principal moments of inertia must be positive");
    if (!(dt > 0))
        throw std::invalid_argument("rigid integrator time step must be positive, got " +
                                    std::to_string(dt));
}

// skew(a) b = a x b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
    Eigen::Matrix3d s;
    s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
    return s;
}

// Euler's equations in the principal (body) frame, solved for the rate:
//   J_a dw_a/dt = K_a + (J_b - J_c) w_b w_c,   (a, b, c) cyclic,
// which is J dw/dt = K + (J w) x w.
inline Eigen::Vector3d euler_rate(const Eigen::Vector3d& inertia, const Eigen::Vector3d& w,
                                  const Eigen::Vector3d& torque_body) {
    return (torque_body + inertia.cwiseProduct(w).cross(w)).cwiseQuotient(inertia);
}

// The Cayley map Cay(skew(a)) = (I - skew(a)/2)^-1 (I + skew(a)/2) is a
// rotation about a by the angle 2 atan(|a|/2) (= |a| - |a|^3/12 + ...); it is
// orthogonal in exact arithmetic and leaves a itself unchanged. In closed form
//   Cay = [(1 - |a|^2/4) I + skew(a) + a a^T / 2] / (1 + |a|^2/4) = I + D,
//   D = [skew(a) + skew(a)^2 / 2] / (1 + |a|^2/4),  skew(a)^2 = a a^T - |a|^2 I.
// This returns D. Apply it as R + R D rather than R (I + D): the rounding of
// the diagonal 1 + D_ii is the same every step of a steady spin, so R (I + D)
// loses orthogonality linearly (1.2e-10 to 2e-10 after 1e6 steps of a steady
// spin with |a| = 5e-4 to 1e-3), while
// R + R D only accumulates rounding that varies with R (1e-13 after 1e6 steps).
inline Eigen::Matrix3d cayley_increment(const Eigen::Vector3d& a) {
    const double quarter = 0.25 * a.squaredNorm();
    Eigen::Matrix3d d =
        skew(a) + 0.5 * (a * a.transpose()) - (2.0 * quarter) * Eigen::Matrix3d::Identity();
    return d / (1.0 + quarter);
}

}  // namespace swell::plugins::rigid
