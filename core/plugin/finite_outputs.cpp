#include "plugin/finite_outputs.hpp"

#include <charconv>
#include <cmath>

namespace swell {

std::size_t first_non_finite(const double* values, std::size_t n) {
    // v - v is 0 for a finite v and NaN for NaN and both infinities, so one
    // sum tells whether any value is not finite; it vectorises (any order of
    // the sum gives the same answer), and the index is looked for only then.
    double sum = 0;
#pragma omp simd reduction(+ : sum)
    for (std::size_t i = 0; i < n; ++i)
        sum += values[i] - values[i];
    if (sum == 0)
        return n;
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(values[i]))
            return i;
    return n;
}

std::string non_finite_members(const RigidBodyState& s) {
    std::string list;
    auto check = [&](bool finite, const char* name) {
        if (!finite)
            list += (list.empty() ? "" : ", ") + std::string(name);
    };
    check(std::isfinite(s.mass), "mass");
    check(s.principal_inertia.allFinite(), "principal_inertia");
    check(s.position.allFinite(), "position");
    check(s.velocity.allFinite(), "velocity");
    check(s.velocity_half.allFinite(), "velocity_half");
    check(s.orientation.allFinite(), "orientation");
    check(s.angular_velocity.allFinite(), "angular_velocity");
    check(s.angular_velocity_body_half.allFinite(), "angular_velocity_body_half");
    return list;
}

std::size_t first_non_finite(const std::vector<PointForce>& forces) {
    for (std::size_t k = 0; k < forces.size(); ++k)
        if (!forces[k].force.allFinite() || !forces[k].body_point.allFinite())
            return k;
    return forces.size();
}

std::string format_number(double x) {
    char text[32];
    const auto end =
        std::to_chars(text, text + sizeof text, x).ptr;  // the shortest that reads back
    return std::string(text, end);
}

std::string format_vector(const Eigen::Vector3d& v) {
    return "(" + format_number(v[0]) + ", " + format_number(v[1]) + ", " + format_number(v[2]) +
           ")";
}

}  // namespace swell
