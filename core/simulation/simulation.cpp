// Building a simulation from a resolved scene: only what the scene names is
// loaded, allocated and run.
#include "simulation/simulation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <unordered_map>

#include "errors.hpp"
#include "fluid/fluid_fields.hpp"
#include "fluid/fluid_rates.hpp"
#include "geometry/lattice.hpp"
#include "geometry/tank.hpp"
#include "plugin/finite_outputs.hpp"
#include "rigid/body_geometry.hpp"
#include "rigid/rigid_coupling.hpp"
#include "scene/plain_name.hpp"

namespace swell {

namespace {
// Makes the plugin object the scene describes at `pointer` and says who it
// is in `origin`; a plugin's refusal is reported at that place in the scene.
template <class Interface>
std::unique_ptr<Interface> create_at(LoadedScene& scene, const std::string& pointer,
                                     PluginContext context, PluginOrigin& origin) {
    const Json& value = scene.resolved[Json::json_pointer(pointer)];
    const std::string type = value["type"].get<std::string>();
    context.pointer = pointer;
    try {
        auto object = scene.registry->create<Interface>(type, Parameters(value, pointer), context);
        origin = scene.registry->origin(Interface::category_name, type, pointer);
        return object;
    } catch (const InputError& e) {
        scene.source.fail(pointer, e.what());
    }
}

// 0.6, not 0.6000000000000001: for messages about lengths.
std::string short_number(double value) {
    std::ostringstream text;
    text << std::setprecision(6) << value;
    return text.str();
}

}  // namespace

Simulation::Simulation(LoadedScene& scene) : particles_(scene.dimension) {
    const SceneSettings settings = read_scene_settings(scene.resolved);
    domain_.dimension = scene.dimension;
    domain_.min = settings.domain_min;
    domain_.max = settings.domain_max;
    gravity_ = settings.gravity;
    dt_ = fixed_dt_ = previous_dt_ = settings.step;
    cfl_steps_ = settings.cfl_steps;
    cfl_ = settings.cfl;
    pair_terms_.measure_separation_rate = cfl_steps_;
    end_time_ = settings.end;
    min_density_ratio_ = settings.min_density_ratio;
    max_density_ratio_ = settings.max_density_ratio;
    sort_every_ = settings.sort_every;

    PluginContext context;
    context.dimension = scene.dimension;
    context.gravity = gravity_;
    if (settings.fluid) {
        fluid_ = make_fluid_model(scene, *settings.fluid, context);
        // Set up here, not in make_fluid_model: it points into the model's
        // eos table, which must already be where it stays.
        if (fluid_->wall_density == WallDensity::Extrapolated)
            fluid_->wall_pressure =
                ExtrapolatedWallPressure(fluid_->eos_table, settings.fluid->wall_tension);
        place_points(scene, settings, context);
    }
    set_up_boundaries(scene, settings.boundaries, context);
    // Every wall is placed now.
    crossings_ = WallCrossings(domain_, settings.fluid && settings.fluid->no_penetration);
    list_phases();
    if (fluid_) {
        if (settings.fluid->hydrostatic_surface)
            set_hydrostatic_density(*settings.fluid->hydrostatic_surface, scene.source);
        update_pressure_checked(CallSite::setup("initial pressure", &scene.source));
    }
}

// The fluid's constants and plugins; each plugin asked once here for what the
// loop needs of it (support, sound speed, the eos sampled), so that a faulty
// one is caught at set-up with its name, not mid-run. Fills the context's
// fluid constants for the plugins made after it.
FluidModel Simulation::make_fluid_model(LoadedScene& scene, const FluidSettings& f,
                                        PluginContext& context) const {
    const int dim = scene.dimension;
    FluidModel model;
    model.rest_density = f.rest_density;
    model.spacing = f.spacing;
    model.h = model.spacing * f.smoothing_ratio;
    model.point_mass = model.rest_density * std::pow(model.spacing, dim);
    context.spacing = model.spacing;
    context.smoothing_length = model.h;
    context.rest_density = model.rest_density;

    model.kernel = create_at<Kernel>(scene, "/fluid/kernel", context, model.kernel_origin);
    model.eos = create_at<EquationOfState>(scene, "/fluid/eos", context, model.eos_origin);
    // The kernel is asked for values only here, so a kernel that returns
    // NaN or an infinity anywhere in its support is caught here, once.
    const CallSite tabulating = CallSite::setup("tabulating the kernel", &scene.source);
    const double support =
        call_plugin(model.kernel_origin, tabulating, [&] { return model.kernel->support(); });
    if (!std::isfinite(support) || support <= 0)
        throw_plugin_fault(model.kernel_origin, tabulating, "returned an invalid value",
                           "support() = " + format_number(support) +
                               "; expected a finite number > 0 (in units of h)");
    model.table = call_plugin(model.kernel_origin, tabulating,
                              [&] { return KernelTable(*model.kernel, model.h, dim); });
    if (const double q = model.table.first_non_finite_q(); q >= 0)
        throw_plugin_fault(
            model.kernel_origin, tabulating, "returned a non-finite value",
            "a value or derivative that is not finite at q = " + format_number(q) + " (q = |r|/h)");
    const CallSite sound = CallSite::setup("sound speed", &scene.source);
    model.sound_speed =
        call_plugin(model.eos_origin, sound, [&] { return model.eos->sound_speed(); });
    if (!std::isfinite(model.sound_speed) || model.sound_speed <= 0)
        throw_plugin_fault(model.eos_origin, sound, "returned an invalid value",
                           "sound_speed() = " + format_number(model.sound_speed) +
                               " m/s; expected a finite number > 0");
    model.wall_density = f.wall_density;
    model.viscosity = {f.artificial_viscosity, model.sound_speed, model.h, f.riemann_dissipation};
    model.diffusion.type = f.density_diffusion;
    model.diffusion.delta = f.density_diffusion_delta;
    model.diffusion.h = model.h;
    model.diffusion.sound_speed = model.sound_speed;
    model.diffusion.gravity = gravity_;
    if (model.wall_density == WallDensity::Extrapolated ||
        model.diffusion.type == DensityDiffusion::Type::Fourtakas) {
        const CallSite sampling = CallSite::setup("sampling the equation of state", &scene.source);
        const std::vector<double> rho = EquationOfStateTable::sample_densities(
            model.rest_density, min_density_ratio_, max_density_ratio_);
        std::vector<double> p(rho.size());
        call_plugin(model.eos_origin, sampling,
                    [&] { model.eos->pressure(rho.data(), p.data(), rho.size()); });
        if (const std::size_t k = first_non_finite(p.data(), p.size()); k < p.size())
            throw_plugin_fault(model.eos_origin, sampling, "returned a non-finite value",
                               "p(" + format_number(rho[k]) + ") = " + format_number(p[k]) + " Pa");
        try {
            model.eos_table = EquationOfStateTable(rho, p);
        } catch (const std::invalid_argument& e) {
            throw_plugin_fault(model.eos_origin, sampling, "returned an invalid value", e.what());
        }
    }
    model.precision = f.precision;
    return model;
}

// The fields a fluid needs, then its points: blocks of fluid, wall boxes,
// tanks and bodies, in the scene's order.
void Simulation::place_points(LoadedScene& scene, const SceneSettings& settings,
                              const PluginContext& context) {
    for (const char* name : {field::velocity, field::velocity_half, field::acceleration})
        particles_.declare_vector(name);
    particles_.declare_scalar(field::density, fluid_->rest_density);
    particles_.declare_scalar(field::density_rate);
    particles_.declare_scalar(field::pressure);
    particles_.declare_scalar(field::mass, fluid_->point_mass);

    const std::vector<PointBox>& blocks = settings.fluid->blocks;
    for (std::size_t b = 0; b < blocks.size(); ++b)
        add_box_points(scene.source, blocks[b], Kind::Fluid, "/fluid/blocks/" + std::to_string(b));
    for (std::size_t w = 0; w < settings.walls.size(); ++w) {
        const PointBox& wall = settings.walls[w];
        add_box_points(scene.source, wall, Kind::Wall, "/walls/" + std::to_string(w));
        domain_.walls.push_back(WallRegion{"walls_" + std::to_string(w), wall.min, wall.max});
    }
    for (std::size_t t = 0; t < settings.tanks.size(); ++t)
        add_tank_points(settings.tanks[t], "tank_" + std::to_string(t));
    for (std::size_t b = 0; b < settings.bodies.size(); ++b)
        add_body(scene, settings.bodies[b], b, context);
}

// The boundary conditions, in the scene's order: each sets itself up on the
// points placed so far and may make axes periodic or open the domain.
void Simulation::set_up_boundaries(LoadedScene& scene, std::size_t count,
                                   const PluginContext& context) {
    const int dim = scene.dimension;
    for (std::size_t b = 0; b < count; ++b) {
        const std::string pointer = "/boundaries/" + std::to_string(b);
        boundary_origins_.emplace_back();
        boundaries_.push_back(
            create_at<BoundaryCondition>(scene, pointer, context, boundary_origins_.back()));
        BoundaryCondition& condition = *boundaries_.back();
        const CallSite setup = CallSite::setup("set-up", &scene.source);
        const std::array<bool, 3> periodic_before = domain_.periodic;
        call_plugin(boundary_origins_.back(), setup, [&] { condition.setup(particles_, domain_); });
        domain_open_ = domain_open_ || call_plugin(boundary_origins_.back(), setup,
                                                   [&] { return condition.opens_domain(); });
        // A periodic axis too short for the support would stop the first
        // step's neighbour search: bad input, refused at the condition that
        // made the axis periodic.
        for (int d = 0; fluid_ && d < dim; ++d)
            if (domain_.periodic[d] && !periodic_before[d] &&
                !period_holds_three_radii(domain_.length(d), fluid_->table.radius()))
                scene.source.fail(pointer, std::string("expected the periodic axis ") + "xyz"[d] +
                                               " at least 3 support radii long (" +
                                               short_number(3 * fluid_->table.radius()) +
                                               "), found the domain " +
                                               short_number(domain_.length(d)) +
                                               " long along it: enlarge the domain or make "
                                               "/fluid/spacing smaller");
    }
}

// The phases this scene runs, in the order of Simulation::step(); the others return at once.
void Simulation::list_phases() {
    const bool bc = !boundaries_.empty();
    if (bc)
        phases_.push_back("boundaries (before forces)");
    if (fluid_) {
        phases_.push_back("neighbour search");
        phases_.push_back("fluid forces");
        if (cfl_steps_)
            phases_.push_back("time step");
        if (!bodies_.empty())
            phases_.push_back("body loads");
        for (const auto& b : bodies_)
            if (b.controller) {
                phases_.push_back("controllers");
                break;
            }
        if (!bodies_.empty())
            phases_.push_back("rigid integration");
        for (const char* phase : {"kick", "continuity", "drift"})
            phases_.push_back(phase);
    }
    if (bc)
        phases_.push_back("boundaries (after integration)");
    if (fluid_)
        phases_.push_back("health checks");
}

void Simulation::update_pressure_checked(const CallSite& site) {
    call_plugin(fluid_->eos_origin, site, [&] { update_pressure(particles_, *fluid_->eos); });
    const double* p = particles_.scalar(field::pressure);
    const std::size_t i = first_non_finite(p, particles_.size());
    if (i == particles_.size())
        return;
    throw_plugin_fault(fluid_->eos_origin, site, "returned a non-finite value",
                       "a pressure of " + format_number(p[i]) + " Pa for the density " +
                           format_number(particles_.scalar(field::density)[i]) + " kg/m^3 of " +
                           to_string(particles_.kind()[i]) + " point " +
                           std::to_string(particles_.id()[i]));
}

void Simulation::add_points_with_velocity(const std::vector<Eigen::Vector3d>& points, Kind kind,
                                          const Eigen::Vector3d& velocity) {
    const std::size_t first = particles_.add_points(points.size(), kind);
    for (std::size_t k = 0; k < points.size(); ++k) {
        particles_.set_vector_at(field::position, first + k, points[k]);
        particles_.set_vector_at(field::velocity, first + k, velocity);
        particles_.set_vector_at(field::velocity_half, first + k, velocity);
    }
}

void Simulation::add_body(LoadedScene& scene, const BodySettings& spec, std::size_t index,
                          const PluginContext& context) {
    const std::string pointer = "/bodies/" + std::to_string(index);
    const int dim = particles_.dimension();
    if (bodies_.empty()) {
        particles_.declare_scalar(field::body, -1.0);
        particles_.declare_vector(field::body_offset);
        particles_.declare_vector(field::rigid_force);
    }
    RigidBody body;
    body.name = spec.name;
    // The body's series is NAME.csv in the run folder: the name must make a
    // plain file name that no other output uses.
    if (!is_plain_name(body.name) || body.name == "series" || body.name == "probes")
        scene.source.fail(pointer + "/name", std::string("expected a name of ") + plain_name_rule +
                                                 " other than 'series' and 'probes' (it names "
                                                 "the body's NAME.csv), found \"" +
                                                 body.name + "\"");
    for (const auto& other : bodies_)
        if (other.name == body.name)
            scene.source.fail(pointer + "/name", "expected a name no other body has, found \"" +
                                                     body.name + "\" twice");
    body.hold_until = spec.hold_until;
    // Degrees of freedom by name; a 2D body moves along x, y and turns about z only.
    const std::vector<std::string> dofs =
        dim == 3 ? std::vector<std::string>{"x", "y", "z", "rx", "ry", "rz"}
                 : std::vector<std::string>{"x", "y", "rz"};
    auto read_dofs = [&](const char* key, const std::vector<std::string>& names,
                         std::array<bool, 3>& translation, std::array<bool, 3>& rotation) {
        for (std::size_t k = 0; k < names.size(); ++k) {
            const std::string& dof = names[k];
            if (std::find(dofs.begin(), dofs.end(), dof) == dofs.end())
                scene.source.fail(
                    pointer + "/" + key + "/" + std::to_string(k),
                    "expected one of " + Json(dofs).dump() + ", found \"" + dof + "\"");
            (dof.size() == 2 ? rotation : translation)[dof.back() - 'x'] = true;
        }
    };
    read_dofs("hold_free", spec.hold_free, body.hold_free_translation, body.hold_free_rotation);
    read_dofs("locked", spec.locked, body.locked_translation, body.locked_rotation);
    body.volume_correction = spec.volume_correction;
    body.contact_period_steps = spec.contact_period_steps;
    body.contact_damping_ratio = spec.contact_damping_ratio;
    body.force_reading = spec.force_reading;

    const std::vector<Box>& boxes = spec.boxes;
    std::vector<Eigen::Vector3d> points;
    for (std::size_t k = 0; k < boxes.size(); ++k) {
        auto filled = fill_box(boxes[k].min, boxes[k].max, fluid_->spacing, dim);
        if (filled.empty())
            scene.source.fail(pointer + "/boxes/" + std::to_string(k),
                              "expected a box at least one spacing (" +
                                  Json(fluid_->spacing).dump() +
                                  ") wide along every axis, found one that holds no point");
        points.insert(points.end(), filled.begin(), filled.end());
    }
    const MassProperties mp = box_mass_properties(boxes, spec.density, dim);
    const Eigen::Vector3d angles = spec.rotation_degrees * (M_PI / 180.0);
    const Eigen::Matrix3d turn = (Eigen::AngleAxisd(angles[2], Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(angles[1], Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(angles[0], Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
    body.state.mass = mp.mass;
    body.state.principal_inertia = mp.principal_inertia;
    body.state.position = mp.centre;
    body.state.orientation = turn * mp.principal_axes;
    body.initial_orientation = mp.principal_axes;  // angles are reported from the unrotated pose
    body.held_position = mp.centre;
    body.state.velocity = body.state.velocity_half = spec.velocity;
    body.state.angular_velocity = spec.angular_velocity;

    const std::size_t first = particles_.add_points(points.size(), Kind::Rigid);
    for (std::size_t k = 0; k < points.size(); ++k) {
        const Eigen::Vector3d r = turn * (points[k] - mp.centre);
        particles_.set_vector_at(field::position, first + k, mp.centre + r);
        particles_.set_vector_at(field::body_offset, first + k,
                                 body.state.orientation.transpose() * r);
        particles_.scalar(field::body)[first + k] = static_cast<double>(index);
    }

    body.integrator =
        create_at<RigidIntegrator>(scene, pointer + "/integrator", context, body.integrator_origin);
    if (spec.has_controller)
        body.controller =
            create_at<Controller>(scene, pointer + "/controller", context, body.controller_origin);
    bodies_.push_back(std::move(body));
    // A held body's points are walls at rest; a free one's move with it from the start.
    move_rigid_points(particles_, bodies_, 0.0);
}

void Simulation::add_tank_points(const TankSettings& tank, const std::string& name) {
    int layers = tank.layers;
    if (layers == 0)  // enough to cover the support from the innermost fluid layer
        layers = static_cast<int>(std::ceil(fluid_->table.radius() / fluid_->spacing - 1e-9));
    const Eigen::Vector3d& lo = tank.min;
    const Eigen::Vector3d& hi = tank.max;
    const bool open_top = tank.open_top;
    add_points_with_velocity(
        tank_walls(lo, hi, fluid_->spacing, layers, open_top, particles_.dimension()), Kind::Wall,
        tank.velocity);
    for (WallRegion& r :
         tank_wall_regions(lo, hi, fluid_->spacing, layers, open_top, particles_.dimension(), name))
        domain_.walls.push_back(std::move(r));
}

// Starts fluid and wall points at p = rho0 g.(x - surface) where that is
// positive, so that a tank at rest starts at rest instead of falling into its
// own compression wave. The density follows from inverting the equation of
// state by bisection, which works for any monotone plugin.
namespace {

// Which wall points have a fluid point within `radius`: the walls the water
// touches at the start. A hash of the fluid points in cells of the radius,
// each wall point looking in the 3^n cells around its own.
std::vector<bool> walls_near_fluid(const ParticleStore& particles, double radius) {
    const int dimension = particles.dimension();
    auto cell_of = [&](std::size_t i) {
        std::array<long long, 3> c{0, 0, 0};
        for (int d = 0; d < dimension; ++d)
            c[d] = static_cast<long long>(
                std::floor(particles.vector(field::position).c[d][i] / radius));
        return c;
    };
    auto key = [](const std::array<long long, 3>& c) {
        return (static_cast<unsigned long long>(c[0]) * 73856093ULL) ^
               (static_cast<unsigned long long>(c[1]) * 19349663ULL) ^
               (static_cast<unsigned long long>(c[2]) * 83492791ULL);
    };
    std::unordered_multimap<unsigned long long, std::size_t> fluid;
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (particles.kind()[i] == Kind::Fluid)
            fluid.emplace(key(cell_of(i)), i);
    std::vector<bool> near(particles.size(), false);
    const int reach_z = dimension == 3 ? 1 : 0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (particles.kind()[i] != Kind::Wall)
            continue;
        const auto c = cell_of(i);
        const Eigen::Vector3d xi = particles.vector_at(field::position, i);
        for (long long a = -1; a <= 1 && !near[i]; ++a)
            for (long long b = -1; b <= 1 && !near[i]; ++b)
                for (long long e = -reach_z; e <= reach_z && !near[i]; ++e) {
                    const auto range = fluid.equal_range(key({c[0] + a, c[1] + b, c[2] + e}));
                    for (auto it = range.first; it != range.second && !near[i]; ++it)
                        near[i] =
                            (particles.vector_at(field::position, it->second) - xi).squaredNorm() <
                            radius * radius;
                }
    }
    return near;
}

}  // namespace

// Fluid points below the surface, and the continuity walls the water touches
// (a wall point with a fluid point within the kernel's support), start at the
// hydrostatic pressure; a dry floor, an obstacle the water has not reached
// and the walls above the water stay at rest density.
void Simulation::set_hydrostatic_density(const Eigen::Vector3d& surface,
                                         const SceneSource& source) {
    const CallSite site = CallSite::setup("hydrostatic start", &source);
    const double rho0 = fluid_->rest_density;
    double* rho = particles_.scalar(field::density);
    const Kind* kind = particles_.kind();
    const std::vector<bool> wet = fluid_->walls_by_continuity()
                                      ? walls_near_fluid(particles_, fluid_->table.radius())
                                      : std::vector<bool>(particles_.size(), false);
    for (std::size_t i = 0; i < particles_.size(); ++i) {
        if (kind[i] != Kind::Fluid && (kind[i] != Kind::Wall || !wet[i]))
            continue;
        const double target =
            rho0 * gravity_.dot(particles_.vector_at(field::position, i) - surface);
        if (target <= 0)
            continue;
        double lo = rho0, hi = 2 * rho0;
        for (int iteration = 0; iteration < 60; ++iteration) {
            const double mid = 0.5 * (lo + hi);
            double p = 0;
            call_plugin(fluid_->eos_origin, site, [&] { fluid_->eos->pressure(&mid, &p, 1); });
            if (!std::isfinite(p))  // every comparison with NaN is false: it would go unseen
                throw_plugin_fault(fluid_->eos_origin, site, "returned a non-finite value",
                                   "a pressure of " + format_number(p) + " Pa for the density " +
                                       format_number(mid) + " kg/m^3");
            (p < target ? lo : hi) = mid;
        }
        rho[i] = 0.5 * (lo + hi);
    }
}

void Simulation::add_box_points(const SceneSource& source, const PointBox& box, Kind kind,
                                const std::string& pointer) {
    const auto points = fill_box(box.min, box.max, fluid_->spacing, particles_.dimension());
    if (points.empty())
        source.fail(pointer, "expected a box at least one spacing (" +
                                 Json(fluid_->spacing).dump() +
                                 ") wide along every axis, found one that holds no point");
    add_points_with_velocity(points, kind, box.velocity);
}

StepContext Simulation::context() {
    return StepContext{particles_,
                       domain_,
                       time_,
                       dt_,
                       step_,
                       fluid_ ? fluid_->h : 0.0,
                       fluid_ ? fluid_->spacing : 0.0,
                       fluid_ ? fluid_->rest_density : 0.0,
                       PointLedger{}};
}

Simulation::SpeedAndAcceleration Simulation::largest_speed_and_acceleration() const {
    const int dim = particles_.dimension();
    const ConstVectorColumns u = particles_.vector(field::velocity);
    const ConstVectorColumns a = particles_.vector(field::acceleration);
    const Kind* kind = particles_.kind();
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles_.size());
    double u2_max = 0, a2_max = 0;
#pragma omp parallel for schedule(static) reduction(max : u2_max, a2_max)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (kind[i] != Kind::Fluid && kind[i] != Kind::Wall)
            continue;
        double u2 = 0, a2 = 0;
        for (int d = 0; d < dim; ++d) {
            u2 += u.c[d][i] * u.c[d][i];
            a2 += a.c[d][i] * a.c[d][i];
        }
        u2_max = std::max(u2_max, u2);
        a2_max = std::max(a2_max, a2);
    }
    return {std::sqrt(u2_max), std::sqrt(a2_max)};
}

Simulation::StepLimits Simulation::step_limits() const {
    StepLimits limits;
    if (!fluid_)
        return limits;
    const SpeedAndAcceleration largest = largest_speed_and_acceleration();
    const double u_max = largest.speed;
    const double a_max = std::max(largest.acceleration, gravity_.norm());
    const double c = fluid_->sound_speed;
    // The acoustic coefficient follows the stability map (docs/performance.md):
    // the dam break and the surfing scene ran stable up to c tau / h = 1.0
    // (tau (c + |u|) / h about 1.1) and blew up from 1.4, with or without
    // viscosity; 0.5 keeps a factor of two from that edge.
    constexpr double acoustic_coefficient = 0.5;
    limits.acoustic = acoustic_coefficient * fluid_->h / (c + u_max);
    limits.force = a_max > 0 ? 0.25 * std::sqrt(fluid_->h / a_max) : INFINITY;
    std::ostringstream text;
    text << std::setprecision(4) << "acoustic " << acoustic_coefficient
         << " h/(c + |u|max) = " << acoustic_coefficient << "*" << fluid_->h << "/(" << c << " + "
         << u_max << ") = " << limits.acoustic << " s; force 0.25 sqrt(h/|a|max) = 0.25 sqrt("
         << fluid_->h << "/" << a_max << ") = " << limits.force << " s; h is the smoothing length";
    limits.text = text.str();
    return limits;
}

double Simulation::kinetic_energy() const {
    if (!fluid_)
        return 0;
    const ConstVectorColumns u = particles_.vector(field::velocity);
    const double* m = particles_.scalar(field::mass);
    double e = 0;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
        if (particles_.kind()[i] != Kind::Fluid)
            continue;
        double u2 = 0;
        for (int d = 0; d < particles_.dimension(); ++d)
            u2 += u.c[d][i] * u.c[d][i];
        e += 0.5 * m[i] * u2;
    }
    return e;
}

double Simulation::total_mass() const {
    if (!fluid_)
        return 0;
    const double* m = particles_.scalar(field::mass);
    double total = 0;
    for (std::size_t i = 0; i < particles_.size(); ++i)
        if (particles_.kind()[i] == Kind::Fluid)
            total += m[i];
    return total;
}

double Simulation::max_density_deviation() const {
    if (!fluid_)
        return 0;
    const double* rho = particles_.scalar(field::density);
    double worst = 0;
    for (std::size_t i = 0; i < particles_.size(); ++i)
        if (particles_.kind()[i] == Kind::Fluid)
            worst = std::max(worst, std::abs(rho[i] / fluid_->rest_density - 1.0));
    return worst;
}

// The compressibility of the flow as a whole; the maximum is set by a few
// points (a splash, an impact), the mean by the Mach number (about M^2).
double Simulation::mean_density_deviation() const {
    if (!fluid_)
        return 0;
    const double* rho = particles_.scalar(field::density);
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < particles_.size(); ++i)
        if (particles_.kind()[i] == Kind::Fluid) {
            sum += std::abs(rho[i] / fluid_->rest_density - 1.0);
            ++n;
        }
    return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace swell
