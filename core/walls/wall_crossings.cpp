#include "walls/wall_crossings.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "fluid/fluid_fields.hpp"

namespace swell {

// Liang and Barsky's clipping: the parameters t in [0, 1] of the path inside
// the box along each axis, intersected; the entry is where the last of them begins.
std::optional<BoxEntry> path_entry(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                   const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                   int dimension) {
    bool starts_inside = true;
    for (int d = 0; d < dimension; ++d)
        starts_inside = starts_inside && p0[d] > lo[d] && p0[d] < hi[d];
    if (starts_inside)
        return std::nullopt;
    BoxEntry entry;
    double latest_in = -INFINITY, t_out = 1;
    for (int d = 0; d < dimension; ++d) {
        const double step = p1[d] - p0[d];
        if (step == 0) {
            if (!(p0[d] > lo[d] && p0[d] < hi[d]))
                return std::nullopt;  // beside the box along d all the way
            continue;
        }
        const double in = ((step > 0 ? lo[d] : hi[d]) - p0[d]) / step;   // through this face
        const double out = ((step > 0 ? hi[d] : lo[d]) - p0[d]) / step;  // out of the other
        if (in > latest_in) {
            latest_in = in;
            entry.axis = d;
            entry.face = step > 0 ? lo[d] : hi[d];
        }
        t_out = std::min(t_out, out);
    }
    // Not starting inside, some axis was crossed: latest_in is finite.
    entry.t = std::max(latest_in, 0.0);
    if (entry.t >= t_out || latest_in > 1)
        return std::nullopt;
    return entry;
}

namespace {
bool inside_open_box(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                     int dimension) {
    for (int d = 0; d < dimension; ++d)
        if (!(p[d] > lo[d] && p[d] < hi[d]))
            return false;
    return true;
}
}  // namespace

WallCrossings::WallCrossings(const Domain& domain, bool hold_back) : hold_back_(hold_back) {
    for (const WallRegion& r : domain.walls) {
        auto at = std::find(names_.begin(), names_.end(), r.name);
        if (at == names_.end()) {
            names_.push_back(r.name);
            at = names_.end() - 1;
        }
        name_of_region_.push_back(static_cast<std::size_t>(at - names_.begin()));
    }
    crossed_.assign(names_.size(), 0);
    held_back_.assign(names_.size(), 0);
}

void WallCrossings::count(ParticleStore& particles, const Domain& domain, double dt) {
    if (domain.walls.empty())
        return;
    const int dim = particles.dimension();
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
    const VectorColumns x = particles.vector(field::position);
    const VectorColumns u = particles.vector(field::velocity);
    const VectorColumns u_half = particles.vector(field::velocity_half);
    const Kind* kind = particles.kind();
    const bool hold_back = hold_back_;
    for (std::size_t r = 0; r < domain.walls.size(); ++r) {
        const WallRegion& wall = domain.walls[r];
        std::int64_t entered = 0;
#pragma omp parallel for schedule(static) reduction(+ : entered)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if (kind[i] != Kind::Fluid)
                continue;
            Eigen::Vector3d p1 = Eigen::Vector3d::Zero(), p0 = Eigen::Vector3d::Zero();
            for (int d = 0; d < dim; ++d) {
                p1[d] = x.c[d][i];
                if (domain.periodic[d]) {  // the wall is placed in wrapped coordinates
                    const double length = domain.length(d);
                    p1[d] -= length * std::floor((p1[d] - domain.min[d]) / length);
                }
                p0[d] = p1[d] - u_half.c[d][i] * dt;
            }
            // Almost every path lies wholly on the far side of some face of
            // the box: it cannot reach the open box, and path_entry (a call
            // and two divisions an axis) would say so.
            bool apart = false;
            for (int d = 0; d < dim; ++d)
                apart = apart || std::max(p0[d], p1[d]) <= wall.min[d] ||
                        std::min(p0[d], p1[d]) >= wall.max[d];
            if (apart)
                continue;
            const std::optional<BoxEntry> e = path_entry(p0, p1, wall.min, wall.max, dim);
            if (!e)
                continue;
            ++entered;
            if (!hold_back)
                continue;
            // The step's motion into the wall is undone: the point keeps its
            // height above the face from before the step and slides along it;
            // no velocity into the wall. Put on the face itself, as this did
            // before, a point sits half a spacing from the wall's first row and
            // is caught again at every step it is pushed down: such points
            // gathered into a sheet on the surfing channel's floor that grew
            // until it blew up (docs/decisions.md, "Held back onto the face").
            const int a = e->axis;
            Eigen::Vector3d q = p1;
            q[a] = p0[a];
            // Sliding along this wall may end inside another (at a corner)
            // that was checked before this one: then the whole step is undone.
            const bool in_another = std::any_of(
                domain.walls.begin(), domain.walls.end(),
                [&](const WallRegion& w) { return inside_open_box(q, w.min, w.max, dim); });
            if (in_another)
                q = p0;
            for (int d = 0; d < dim; ++d)
                x.c[d][i] += q[d] - p1[d];
            const double into = p1[a] - p0[a];
            if (into * u_half.c[a][i] > 0)
                u_half.c[a][i] = 0;
            if (into * u.c[a][i] > 0)
                u.c[a][i] = 0;
        }
        (hold_back ? held_back_ : crossed_)[name_of_region_[r]] += entered;
    }
}

std::int64_t WallCrossings::total_crossed() const {
    return std::accumulate(crossed_.begin(), crossed_.end(), std::int64_t{0});
}

std::int64_t WallCrossings::total_held_back() const {
    return std::accumulate(held_back_.begin(), held_back_.end(), std::int64_t{0});
}

void WallCrossings::restore(const std::vector<std::int64_t>& crossed,
                            const std::vector<std::int64_t>& held_back) {
    if (crossed.size() != names_.size() || held_back.size() != names_.size())
        throw std::logic_error("WallCrossings::restore: the counts of other walls");
    crossed_ = crossed;
    held_back_ = held_back;
}

}  // namespace swell
