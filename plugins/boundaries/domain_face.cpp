#include "domain_face.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace swell::plugins {

namespace {
const char* axis_name(int axis) {
    return axis == 0 ? "x" : axis == 1 ? "y" : "z";
}
std::string number(double v) {
    return Json(v).dump();
}
}  // namespace

std::vector<ParameterSpec> DomainFace::rectangle_parameters(const std::string& what) {
    return {
        choice("face", {"x-", "x+", "y-", "y+", "z-", "z+"})
            .describe("the face of " + what + " (\"z-\": the face at the domain's min z)"),
        vector("min").unit_of("m").describe(
            "one corner of " + what +
            "'s rectangle; its component along the face's normal is the face's coordinate"),
        vector("max").unit_of("m").describe("the opposite corner of " + what + "'s rectangle"),
    };
}

DomainFace DomainFace::of(const Parameters& parameters, const PluginContext& context,
                          const char* type) {
    require_fluid(context, type);
    const std::string name = parameters.string("face");
    DomainFace f;
    f.axis = name.at(0) - 'x';
    f.inward = name.at(1) == '-' ? 1.0 : -1.0;
    if (f.axis >= context.dimension)
        throw std::invalid_argument("face " + name + " does not exist in 2D");
    return f;
}

FacePatch::FacePatch(const DomainFace& face, const Eigen::Vector3d& min, const Eigen::Vector3d& max,
                     double spacing, int dimension)
    : face_(face), min_(min), max_(max), spacing_(spacing), dimension_(dimension) {
    for (int t = 0; t < dimension; ++t) {
        if (t == face.axis)
            continue;
        const double n = (max[t] - min[t]) / spacing;
        // Past 2^31 spacings along one side no run could hold a row, and
        // llround would have no value to give.
        if (!(n < 2147483648.0))
            throw std::invalid_argument(std::string("the patch is ") + number(max[t] - min[t]) +
                                        " long along " + axis_name(t) + ", " + number(n) +
                                        " spacings (" + number(spacing) +
                                        "): more points than a run can hold");
        count_[t] = std::llround(n);
        if (count_[t] < 1 || std::abs(n - static_cast<double>(count_[t])) > 1e-6)
            throw std::invalid_argument(std::string("the patch is ") + number(max[t] - min[t]) +
                                        " long along " + axis_name(t) +
                                        "; expected a positive whole number of spacings (" +
                                        number(spacing) + ")");
    }
}

void FacePatch::check_on(const Domain& domain) const {
    const double f = face_.coordinate(domain);
    const int a = face_.axis;
    const double slack = 1e-9 * std::max(1.0, std::abs(f));
    if (std::abs(min_[a] - f) > slack || std::abs(max_[a] - f) > slack)
        throw std::invalid_argument(std::string("expected min[") + std::to_string(a) +
                                    "] and max[" + std::to_string(a) + "] on the face " +
                                    axis_name(a) + " = " + number(f) + ", found " +
                                    number(min_[a]) + " and " + number(max_[a]));
    for (int t = 0; t < dimension_; ++t) {
        if (t == a)
            continue;
        const double overlap = std::min(max_[t], domain.max[t]) - std::max(min_[t], domain.min[t]);
        if (!(overlap > 0))
            throw std::invalid_argument(
                std::string("expected the rectangle to overlap the face along ") + axis_name(t) +
                " (the domain runs from " + number(domain.min[t]) + " to " + number(domain.max[t]) +
                "), found it from " + number(min_[t]) + " to " + number(max_[t]) +
                ", beyond the face's edge");
    }
}

std::size_t FacePatch::points_per_row() const {
    return static_cast<std::size_t>(count_[0] * count_[1] * count_[2]);
}

WallRegion FacePatch::solid(const Domain& domain, double thickness, const std::string& name) const {
    WallRegion r{name, min_, max_};
    const int a = face_.axis;
    const double f = face_.coordinate(domain), behind = f - face_.inward * thickness;
    r.min[a] = std::min(f, behind);
    r.max[a] = std::max(f, behind);
    for (int d = dimension_; d < 3; ++d)
        r.min[d] = r.max[d] = 0;
    return r;
}

std::size_t FacePatch::points_in(int layers) const {
    const double n = static_cast<double>(points_per_row()) * std::max(layers, 0);
    return n >= 1.8e19 ? std::numeric_limits<std::size_t>::max() : static_cast<std::size_t>(n);
}

std::vector<Eigen::Vector3d> FacePatch::row(const Domain& domain, double depth) const {
    std::vector<Eigen::Vector3d> points;
    points.reserve(points_per_row());
    const double on_normal = face_.coordinate(domain) - face_.inward * depth;
    for (long long k2 = 0; k2 < count_[2]; ++k2)
        for (long long k1 = 0; k1 < count_[1]; ++k1)
            for (long long k0 = 0; k0 < count_[0]; ++k0) {
                const long long k[3] = {k0, k1, k2};
                Eigen::Vector3d p = Eigen::Vector3d::Zero();
                for (int d = 0; d < dimension_; ++d)
                    p[d] = d == face_.axis ? on_normal
                                           : min_[d] + (static_cast<double>(k[d]) + 0.5) * spacing_;
                points.push_back(p);
            }
    return points;
}

std::size_t add_points(ParticleStore& particles, const std::vector<Eigen::Vector3d>& points,
                       Kind kind, const Eigen::Vector3d& velocity, double density, double mass) {
    const std::size_t first = particles.add_points(points.size(), kind);
    double* rho = particles.scalar(field::density);
    double* m = particles.scalar(field::mass);
    for (std::size_t k = 0; k < points.size(); ++k) {
        particles.set_vector_at(field::position, first + k, points[k]);
        particles.set_vector_at(field::velocity, first + k, velocity);
        particles.set_vector_at(field::velocity_half, first + k, velocity);
        rho[first + k] = density;
        m[first + k] = mass;
    }
    return first;
}

double ghost_source_code(const std::string& pointer) {
    // Plugins made outside a scene (tests) have no pointer: they own code 1.
    const auto slash = pointer.find_last_of('/');
    const std::string index = slash == std::string::npos ? "" : pointer.substr(slash + 1);
    if (index.empty() || index.find_first_not_of("0123456789") != std::string::npos)
        return 1.0;
    return 1.0 + std::stod(index);
}

void declare_ghost_source(ParticleStore& particles) {
    if (!particles.has(ghost_source))
        particles.declare_scalar(ghost_source, 0.0);
}

void require_fluid(const PluginContext& context, const char* type) {
    if (context.spacing <= 0)
        throw std::invalid_argument(std::string("the '") + type +
                                    "' boundary condition needs a fluid; the scene has no /fluid");
}

}  // namespace swell::plugins
