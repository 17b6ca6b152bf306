// Checks that the numbers a plugin returned are finite, right after the call
// that made them, so that a NaN or an infinity is reported as the fault of the
// plugin that returned it rather than found steps later as a blown-up fluid.
// Each check runs once per call (an array, a body's state, a controller's
// forces), never per particle pair.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "swell/controller.hpp"
#include "swell/rigid_integrator.hpp"

namespace swell {

// The index of the first value of values[0..n) that is NaN or infinite, n when none is.
std::size_t first_non_finite(const double* values, std::size_t n);

// The members of `state` that are not finite, as "position, velocity_half"; "" when all are.
std::string non_finite_members(const RigidBodyState& state);

// The index of the first force whose point or force is not finite; forces.size() when none.
std::size_t first_non_finite(const std::vector<PointForce>& forces);

// A double as the shortest text that reads back to it, "nan", "inf" or "-inf", for messages.
std::string format_number(double x);
// "(x, y, z)", each as format_number writes it.
std::string format_vector(const Eigen::Vector3d& v);

}  // namespace swell
