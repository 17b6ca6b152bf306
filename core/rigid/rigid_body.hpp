// A rigid body of the scene: the points that make it (kind Rigid in the
// particle store, tagged with the body's index), its state, and the plugins
// that move it (an integrator, optionally a controller).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "plugin/plugin_fault.hpp"
#include "swell/controller.hpp"
#include "swell/rigid_integrator.hpp"

namespace swell {

// How the fluid's force on a rigid point is read from the paper (docs/method.md, section 5.2).
enum class ForceReading {
    Pressure,  // f_i = -m_i c_V sum_j m_j p_j/rho_j^2 grad W; the weight M g acts at the centre of
               // mass
    Literal,  // f_i = -m_i c_V (sum_j m_j p_j/rho_j^2 grad W + b_i), as printed; no separate weight
};

struct RigidBody {
    std::string name;
    RigidBodyState state;
    Eigen::Matrix3d initial_orientation =
        Eigen::Matrix3d::Identity();  // R(0), for angles since the start
    std::unique_ptr<RigidIntegrator> integrator;
    std::unique_ptr<Controller> controller;             // null: no controller
    PluginOrigin integrator_origin, controller_origin;  // for messages about their faults
    double hold_until = 0;                              // the body stays fixed while t < hold_until
    bool volume_correction = true;                      // c_V = h^n / V_i, else 1
    ForceReading force_reading = ForceReading::Pressure;
    bool started = false;  // false until its first free step
    // The walls' spring-damper on the body: its period in time steps and damping ratio.
    double contact_period_steps = 20, contact_damping_ratio = 1;

    // What acted on it during the last step (for its time series).
    RigidLoads fluid_loads;                // from the fluid's pressure (and b_i, literal reading)
    RigidLoads contact_loads;              // from the walls it touches (walls/wall_contact.hpp)
    long long contact_points = 0;          // its points touching a wall in the last step
    RigidLoads total_loads;                // everything the integrator was given
    std::vector<PointForce> point_forces;  // from the controller
    RigidStepReport report;
    long long unconverged_steps = 0;  // steps whose integrator reported no convergence
    // Sum of |tracking_error| over the steps the controller ran (if it reports
    // one), and their number: the run summary's mean tracking error.
    double tracking_error_sum = 0;
    long long tracking_steps = 0;

    // What stays free during the hold (/bodies/N/hold_free): translation along
    // and rotation about each scene axis; held_position keeps the held translations.
    std::array<bool, 3> hold_free_translation{false, false, false};
    std::array<bool, 3> hold_free_rotation{false, false, false};
    Eigen::Vector3d held_position = Eigen::Vector3d::Zero();

    // What stays held for the whole run (/bodies/N/locked), after the release too.
    std::array<bool, 3> locked_translation{false, false, false};
    std::array<bool, 3> locked_rotation{false, false, false};

    // Whether the body is released at `time` (controlled, free but for what is locked).
    bool free_at(double time) const { return time >= hold_until; }
    // Whether it may move along / turn about scene axis d at `time`.
    bool translates_at(double time, int d) const {
        return !locked_translation[d] && (free_at(time) || hold_free_translation[d]);
    }
    bool turns_at(double time, int d) const {
        return !locked_rotation[d] && (free_at(time) || hold_free_rotation[d]);
    }
    // Whether something is held at `time` (before the release, or locked).
    bool partly_held_at(double time) const {
        for (int d = 0; d < 3; ++d)
            if (!translates_at(time, d) || !turns_at(time, d))
                return true;
        return false;
    }
    // Whether it moves at all at `time`; if not, its points are walls at rest.
    bool moves_at(double time) const {
        for (int d = 0; d < 3; ++d)
            if (translates_at(time, d) || turns_at(time, d))
                return true;
        return false;
    }
};

}  // namespace swell
