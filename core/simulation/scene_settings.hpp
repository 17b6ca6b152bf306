// The sections of a resolved scene that the simulation builds itself from,
// each read once into a typed struct. The scene was checked against its spec
// (scene/scene_spec.cpp) and every default filled in before this runs, so
// reading cannot fail here, and every member below is assigned from the
// scene: none has a default of its own (a scene default lives in the spec
// only, where `swell validate --print`, the schema and the reference read it); what is checked
// later (a body's degrees of freedom, a box too small to hold a point) is checked where it is used,
// with the JSON path kept alongside.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "fluid/fluid_rates.hpp"
#include "rigid/body_geometry.hpp"
#include "rigid/rigid_body.hpp"
#include "swell/parameters.hpp"  // Json

namespace swell {

// How wall points get their density and pressure (/fluid/wall_density).
enum class WallDensity {
    Continuity,    // by the continuity equation, as the fluid (dynamic boundary points)
    Rest,          // always rho0, p = 0: the paper's literal walls
    Extrapolated,  // from the fluid around them (walls/extrapolated_wall_pressure.hpp)
};

// A box of points moving together: a block of fluid (/fluid/blocks/N) or of wall (/walls/N).
struct PointBox {
    Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

// /tanks/N: a box's floor and sides (and lid unless open_top) as wall layers.
struct TankSettings {
    Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    int layers = 0;  // 0: as many as cover the kernel's support
    bool open_top = false;
};

// /fluid, less its plugins (kernel, eos), which are made from their own sections.
struct FluidSettings {
    double rest_density = 0, spacing = 0, smoothing_ratio = 0;
    WallDensity wall_density{};
    double artificial_viscosity = 0;
    double riemann_dissipation = 0;
    DensityDiffusion::Type density_diffusion{};
    double density_diffusion_delta = 0;
    Precision precision{};
    bool no_penetration = false;
    bool wall_tension = false;
    std::optional<Eigen::Vector3d> hydrostatic_surface;
    std::vector<PointBox> blocks;
};

// /bodies/N, less its plugins (integrator, controller).
struct BodySettings {
    std::string name;  // the scene's, else "bodyN"
    std::vector<Box> boxes;
    double density = 0;
    double hold_until = 0;
    std::vector<std::string> hold_free, locked;  // degrees of freedom by name ("x", "ry", ...)
    bool volume_correction = false;
    double contact_period_steps = 0, contact_damping_ratio = 0;
    ForceReading force_reading{};
    Eigen::Vector3d rotation_degrees = Eigen::Vector3d::Zero();  // about x, then y, then z
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(), angular_velocity = Eigen::Vector3d::Zero();
    bool has_controller = false;
};

struct SceneSettings {
    Eigen::Vector3d domain_min = Eigen::Vector3d::Zero(), domain_max = Eigen::Vector3d::Zero();
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
    double step = 0, end = 0;  // /time
    bool cfl_steps = false;    // /time/step_rule "cfl"
    double cfl = 0;
    double min_density_ratio = 0, max_density_ratio = 0;  // /checks
    int sort_every = 0;                                   // /performance
    std::optional<FluidSettings> fluid;                   // absent without /fluid
    std::vector<PointBox> walls;
    std::vector<TankSettings> tanks;
    std::vector<BodySettings> bodies;
    std::size_t boundaries = 0;  // how many /boundaries/N there are (each a plugin)
};

SceneSettings read_scene_settings(const Json& resolved);

}  // namespace swell
