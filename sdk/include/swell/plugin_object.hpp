// The base of every object a plugin factory makes, and what a factory is told.
#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "swell/parameters.hpp"

namespace swell {

// What every plugin object is. State that changes during a run must round-trip
// through save_state / restore_state so that checkpoints hold the whole run.
class PluginObject {
  public:
    virtual ~PluginObject();
    // The object's evolving state (not its parameters) as JSON. Stateless
    // objects keep the default, which saves nothing.
    virtual Json save_state() const { return Json::object(); }
    virtual void restore_state(const Json& /*state*/) {}
};

// Facts about the scene a factory may need to build its object.
struct PluginContext {
    int dimension = 3;            // 2 or 3
    double spacing = 0;           // particle spacing dx [m] (0 when the scene has no fluid)
    double smoothing_length = 0;  // h [m]
    double rest_density = 0;      // rho0 [kg/m^3]
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  // the body force per unit mass [m/s^2]
    std::string pointer;  // where this object is in the scene, e.g. "/fluid/eos"
};

}  // namespace swell
