#include "rigid/rigid_coupling.hpp"

#include <cmath>
#include <utility>

#include "fluid/fluid_fields.hpp"

namespace swell {

namespace {
// r_i - X of rigid point i for a body at `orientation`: from its body-frame
// offset, not from its position, which a periodic axis may have wrapped (the
// body's centre is never wrapped; its points are).
Eigen::Vector3d lever_arm(const Eigen::Matrix3d& orientation, const ConstVectorColumns& offset,
                          std::ptrdiff_t i) {
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (int d = 0; d < 3 && offset.c[d]; ++d)  // 2D: no third column
        b[d] = offset.c[d][i];
    return orientation * b;
}
}  // namespace

void compute_fluid_loads(ParticleStore& particles, const NeighbourList& neighbours,
                         const KernelTable& kernel, const std::vector<double>& p_over_rho2,
                         std::vector<RigidBody>& bodies, const Eigen::Vector3d& gravity,
                         double spacing) {
    const int dim = particles.dimension();
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
    const ConstVectorColumns x = std::as_const(particles).vector(field::position);
    const VectorColumns force = particles.vector(field::rigid_force);
    const double* m = particles.scalar(field::mass);
    const double* body = particles.scalar(field::body);
    const double* q = p_over_rho2.data();
    const Kind* kind = particles.kind();
    const MinimumImage image = neighbours.image();
    // The point's own volume: the paper's h^n is it at h = dx, the paper's
    // only smoothing length; at another h, h^n would scale the force by (h/dx)^n.
    const double volume = std::pow(spacing, dim);
    double self_w, self_f;
    kernel.evaluate(0.0, self_w, self_f);

#pragma omp parallel for schedule(dynamic, 64)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (kind[i] != Kind::Rigid)
            continue;
        const RigidBody& b = bodies[static_cast<std::size_t>(body[i])];
        const double xi = x.c[0][i], yi = x.c[1][i], zi = dim == 3 ? x.c[2][i] : 0.0;
        double gx = 0, gy = 0, gz = 0, number_density = m[i] * self_w;
        const auto* end = neighbours.end(static_cast<std::size_t>(i));
        for (const auto* it = neighbours.begin(static_cast<std::size_t>(i)); it != end; ++it) {
            const std::uint32_t j = *it;
            double dx = xi - x.c[0][j], dy = yi - x.c[1][j];
            double dz = dim == 3 ? zi - x.c[2][j] : 0.0;
            image.apply(dx, dy, dz);
            double w, f;
            kernel.evaluate(std::sqrt(dx * dx + dy * dy + dz * dz), w, f);
            number_density += m[j] * w;
            if (kind[j] != Kind::Fluid && kind[j] != Kind::Ghost)
                continue;
            const double s = m[j] * q[j] * f;
            gx += s * dx;
            gy += s * dy;
            gz += s * dz;
        }
        // V_i = m_i / sum_j m_j W_ij, so c_V = dx^n / V_i = dx^n sum_j m_j W_ij / m_i.
        const double c_v = b.volume_correction ? volume * number_density / m[i] : 1.0;
        const bool literal = b.force_reading == ForceReading::Literal;
        const double g[3] = {gx, gy, gz};
        for (int d = 0; d < dim; ++d)
            force.c[d][i] = -m[i] * c_v * (g[d] + (literal ? gravity[d] : 0.0));
    }

    for (auto& b : bodies)
        b.fluid_loads = RigidLoads{};
    const ConstVectorColumns offset = std::as_const(particles).vector(field::body_offset);
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (kind[i] != Kind::Rigid)
            continue;
        RigidBody& b = bodies[static_cast<std::size_t>(body[i])];
        Eigen::Vector3d f = Eigen::Vector3d::Zero();
        for (int d = 0; d < dim; ++d)
            f[d] = force.c[d][i];
        b.fluid_loads.force += f;
        b.fluid_loads.torque += lever_arm(b.state.orientation, offset, i).cross(f);
    }
}

void set_half_step_velocities(ParticleStore& particles, const std::vector<RigidBody>& bodies,
                              const std::vector<Eigen::Matrix3d>& orientation_before, double time) {
    const int dim = particles.dimension();
    const ConstVectorColumns offset = std::as_const(particles).vector(field::body_offset);
    const VectorColumns u = particles.vector(field::velocity_half);
    const double* body = particles.scalar(field::body);
    const Kind* kind = particles.kind();
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (kind[i] != Kind::Rigid)
            continue;
        const std::size_t k = static_cast<std::size_t>(body[i]);
        const RigidBody& b = bodies[k];
        if (!b.moves_at(time)) {
            for (int d = 0; d < dim; ++d)
                u.c[d][i] = 0;
            continue;
        }
        const Eigen::Vector3d omega = orientation_before[k] * b.state.angular_velocity_body_half;
        const Eigen::Vector3d v =
            b.state.velocity_half + omega.cross(lever_arm(orientation_before[k], offset, i));
        for (int d = 0; d < dim; ++d)
            u.c[d][i] = v[d];
    }
}

void move_rigid_points(ParticleStore& particles, const std::vector<RigidBody>& bodies,
                       double time) {
    const int dim = particles.dimension();
    const VectorColumns x = particles.vector(field::position);
    const VectorColumns u = particles.vector(field::velocity);
    const ConstVectorColumns offset = std::as_const(particles).vector(field::body_offset);
    const double* body = particles.scalar(field::body);
    const Kind* kind = particles.kind();
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (kind[i] != Kind::Rigid)
            continue;
        const RigidBody& body_i = bodies[static_cast<std::size_t>(body[i])];
        if (!body_i.moves_at(time)) {
            for (int d = 0; d < dim; ++d)
                u.c[d][i] = 0;
            continue;
        }
        const RigidBodyState& s = body_i.state;
        Eigen::Vector3d b = Eigen::Vector3d::Zero();
        for (int d = 0; d < dim; ++d)
            b[d] = offset.c[d][i];
        const Eigen::Vector3d r = s.orientation * b;
        const Eigen::Vector3d v = s.velocity + s.angular_velocity.cross(r);
        for (int d = 0; d < dim; ++d) {
            x.c[d][i] = s.position[d] + r[d];
            u.c[d][i] = v[d];
        }
    }
}

}  // namespace swell
