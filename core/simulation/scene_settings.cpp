#include "simulation/scene_settings.hpp"

namespace swell {

namespace {
// [x, y] or [x, y, z]; z = 0 in 2D.
Eigen::Vector3d vector3(const Json& array) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < array.size() && i < 3; ++i)
        v[static_cast<int>(i)] = array[i].get<double>();
    return v;
}

PointBox point_box(const Json& box) {
    return {vector3(box["min"]), vector3(box["max"]), vector3(box["velocity"])};
}

std::vector<std::string> names(const Json& list) {
    std::vector<std::string> out;
    for (const Json& item : list)
        out.push_back(item.get<std::string>());
    return out;
}

FluidSettings fluid_settings(const Json& f) {
    FluidSettings s;
    s.rest_density = f["rest_density"].get<double>();
    s.spacing = f["spacing"].get<double>();
    s.smoothing_ratio = f["smoothing_ratio"].get<double>();
    const std::string walls = f["wall_density"].get<std::string>();
    s.wall_density = walls == "continuity" ? WallDensity::Continuity
                     : walls == "rest"     ? WallDensity::Rest
                                           : WallDensity::Extrapolated;
    s.artificial_viscosity = f["artificial_viscosity"].get<double>();
    s.riemann_dissipation = f["riemann_dissipation"].get<double>();
    const std::string diffusion = f["density_diffusion"].get<std::string>();
    s.density_diffusion = diffusion == "molteni_colagrossi"
                              ? DensityDiffusion::Type::MolteniColagrossi
                          : diffusion == "fourtakas" ? DensityDiffusion::Type::Fourtakas
                                                     : DensityDiffusion::Type::None;
    s.density_diffusion_delta = f["density_diffusion_delta"].get<double>();
    s.precision = f["precision"] == "single" ? Precision::Single : Precision::Double;
    s.no_penetration = f["no_penetration"].get<bool>();
    s.wall_tension = f["wall_tension"].get<bool>();
    if (f.contains("hydrostatic_surface"))
        s.hydrostatic_surface = vector3(f["hydrostatic_surface"]);
    for (const Json& block : f["blocks"])
        s.blocks.push_back(point_box(block));
    return s;
}

BodySettings body_settings(const Json& b, std::size_t index) {
    BodySettings s;
    s.name = b.contains("name") ? b["name"].get<std::string>() : "body" + std::to_string(index);
    for (const Json& box : b["boxes"])
        s.boxes.push_back(Box{vector3(box["min"]), vector3(box["max"])});
    s.density = b["density"].get<double>();
    s.hold_until = b["hold_until"].get<double>();
    s.hold_free = names(b["hold_free"]);
    s.locked = names(b["locked"]);
    s.volume_correction = b["volume_correction"].get<bool>();
    s.contact_period_steps = b["contact_period_steps"].get<double>();
    s.contact_damping_ratio = b["contact_damping_ratio"].get<double>();
    s.force_reading =
        b["force_reading"] == "literal" ? ForceReading::Literal : ForceReading::Pressure;
    s.rotation_degrees = vector3(b["rotation_degrees"]);
    s.velocity = vector3(b["velocity"]);
    s.angular_velocity = vector3(b["angular_velocity"]);
    s.has_controller = b.contains("controller");
    return s;
}
}  // namespace

SceneSettings read_scene_settings(const Json& s) {
    SceneSettings out;
    out.domain_min = vector3(s["domain"]["min"]);
    out.domain_max = vector3(s["domain"]["max"]);
    out.gravity = vector3(s["gravity"]);
    out.step = s["time"]["step"].get<double>();
    out.end = s["time"]["end"].get<double>();
    out.cfl_steps = s["time"]["step_rule"] == "cfl";
    out.cfl = s["time"]["cfl"].get<double>();
    out.min_density_ratio = s["checks"]["min_density_ratio"].get<double>();
    out.max_density_ratio = s["checks"]["max_density_ratio"].get<double>();
    out.sort_every = s["performance"]["sort_every"].get<int>();
    if (s.contains("fluid"))
        out.fluid = fluid_settings(s["fluid"]);
    for (const Json& wall : s["walls"])
        out.walls.push_back(point_box(wall));
    for (const Json& t : s["tanks"])
        out.tanks.push_back({vector3(t["min"]), vector3(t["max"]), vector3(t["velocity"]),
                             static_cast<int>(t["layers"].get<long long>()),
                             t["open_top"].get<bool>()});
    for (std::size_t b = 0; b < s["bodies"].size(); ++b)
        out.bodies.push_back(body_settings(s["bodies"][b], b));
    out.boundaries = s["boundaries"].size();
    return out;
}

}  // namespace swell
