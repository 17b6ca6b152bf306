#include "walls/wall_contact.hpp"

#include <cmath>

#include "fluid/fluid_fields.hpp"
#include "rigid/rigid_coupling.hpp"

namespace swell {

namespace {
// How far point p is inside the box grown by `reach`, and the way out: the
// outward normal of the nearest face. Returns 0 outside.
double penetration(const Eigen::Vector3d& p, const WallRegion& wall, double reach, int dim,
                   Eigen::Vector3d& normal) {
    double depth = INFINITY;
    for (int d = 0; d < dim; ++d) {
        const double below = p[d] - (wall.min[d] - reach);  // out through the min face
        const double above = (wall.max[d] + reach) - p[d];  // out through the max face
        if (below <= 0 || above <= 0)
            return 0;
        if (below < depth) {
            depth = below;
            normal = -Eigen::Vector3d::Unit(d);
        }
        if (above < depth) {
            depth = above;
            normal = Eigen::Vector3d::Unit(d);
        }
    }
    return depth;
}
}  // namespace

void compute_wall_contact(const ParticleStore& particles, const Domain& domain,
                          std::vector<RigidBody>& bodies, double spacing, double dt) {
    for (RigidBody& b : bodies) {
        b.contact_loads = RigidLoads{};
        b.contact_points = 0;
    }
    if (domain.walls.empty() || bodies.empty())
        return;
    const int dim = particles.dimension();
    const ConstVectorColumns x = particles.vector(field::position);
    const ConstVectorColumns u = particles.vector(field::velocity);
    const ConstVectorColumns offset = particles.vector(field::body_offset);
    const double* body = particles.scalar(field::body);
    const Kind* kind = particles.kind();
    const double reach = 0.5 * spacing;

    struct Touch {
        std::size_t point;
        double depth;
        Eigen::Vector3d normal;
    };
    // Per body, per wall: the points in contact (few; most steps none).
    for (std::size_t w = 0; w < domain.walls.size(); ++w) {
        std::vector<std::vector<Touch>> touches(bodies.size());
        for (std::size_t i = 0; i < particles.size(); ++i) {
            if (kind[i] != Kind::Rigid)
                continue;
            Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
            for (int d = 0; d < dim; ++d)
                p[d] = x.c[d][i];
            if (const double depth = penetration(p, domain.walls[w], reach, dim, n); depth > 0)
                touches[static_cast<std::size_t>(body[i])].push_back({i, depth, n});
        }
        for (std::size_t k = 0; k < bodies.size(); ++k) {
            if (touches[k].empty())
                continue;
            RigidBody& b = bodies[k];
            const double omega = 2 * M_PI / (b.contact_period_steps * dt);
            const double share = b.state.mass / static_cast<double>(touches[k].size());
            for (const Touch& t : touches[k]) {
                Eigen::Vector3d v = Eigen::Vector3d::Zero(), r = Eigen::Vector3d::Zero();
                for (int d = 0; d < dim; ++d) {
                    v[d] = u.c[d][t.point];
                    r[d] = offset.c[d][t.point];
                }
                const double normal_speed = v.dot(t.normal);
                const double push = share * (omega * omega * t.depth -
                                             2 * b.contact_damping_ratio * omega * normal_speed);
                if (push <= 0)
                    continue;  // walls push, never pull
                const Eigen::Vector3d f = push * t.normal;
                b.contact_loads.force += f;
                b.contact_loads.torque += (b.state.orientation * r).cross(f);
            }
            b.contact_points += static_cast<long long>(touches[k].size());
        }
    }
}

}  // namespace swell
