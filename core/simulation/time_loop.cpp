// The time loop. One call of Simulation::step() is one time step of the
// algorithm (docs/method.md, section 2.4, "One step of the time loop"); each
// phase is a named member function below, timed under its name. A phase whose
// physics the scene does not name returns at once.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "errors.hpp"
#include "fluid/fluid_fields.hpp"
#include "fluid/fluid_rates.hpp"
#include "fluid/leapfrog.hpp"
#include "plugin/finite_outputs.hpp"
#include "rigid/rigid_coupling.hpp"
#include "rigid/step_change.hpp"
#include "simulation/simulation.hpp"
#include "walls/wall_contact.hpp"

namespace swell {

namespace {
// Times a phase: PhaseTimer t(clock, "name"); the phase's work; end of scope.
class PhaseTimer {
  public:
    PhaseTimer(PhaseClock& clock, const char* phase)
        : clock_(clock), phase_(phase), start_(std::chrono::steady_clock::now()) {}
    ~PhaseTimer() {
        clock_.add(
            phase_,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
    }

  private:
    PhaseClock& clock_;
    const char* phase_;
    std::chrono::steady_clock::time_point start_;
};
}  // namespace

void Simulation::step() {
    apply_boundaries_before_forces();  // 1. spawn, convert and remove points
    find_neighbours();                 // 2. cell lists over all points
    compute_forces();                  // 3. pressure from density, fluid accelerations at t
    choose_time_step();                // 3b. tau: fixed, or from the state (step_rule "cfl")
    compute_body_loads();              // 4. the fluid's force and torque on each body, weight
    update_controllers();              // 5. forces at body-fixed points
    integrate_bodies();                // 6a. bodies to t + tau; their points' half-step velocities
    kick_velocities();                 // 6b. fluid u(t - tau/2) -> u(t + tau/2)
    compute_density_rates();           // 6c. continuity with the half-step velocities
    drift();  // 6d. positions and densities to t + tau; rigid points follow
    apply_boundaries_after_integration();  // wrap periodic axes, follow moving layers
    advance_clock();                       // t + tau; this tau is the next kick's tau'
    check_health();                        // 7. stop on NaN, density out of band, lost points
}

void Simulation::advance_clock() {
    ++step_;
    previous_dt_ = dt_;
    if (cfl_steps_)
        time_ += dt_;
    else  // not a running sum: t = 1.5 is hit exactly
        time_ = origin_time_ + static_cast<double>(step_ - origin_step_) * dt_;
}

std::string Simulation::where() const {
    return "step " + std::to_string(step_) + ", t = " + Json(time_).dump() + " s: ";
}

void Simulation::apply_boundaries_before_forces() {
    if (boundaries_.empty())
        return;
    PhaseTimer timer(clock_, "boundaries");
    call_boundaries("boundaries (before forces)", &BoundaryCondition::before_forces);
}

namespace {
// Fluid points, ghosts and all others, in one pass over the kinds.
struct KindCounts {
    std::int64_t fluid = 0, ghosts = 0, others = 0;
};
KindCounts count_kinds(const ParticleStore& particles) {
    const Kind* kind = particles.kind();
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
    std::int64_t fluid = 0, ghosts = 0;
#pragma omp parallel for schedule(static) reduction(+ : fluid, ghosts)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        fluid += kind[i] == Kind::Fluid ? 1 : 0;
        ghosts += kind[i] == Kind::Ghost ? 1 : 0;
    }
    return {fluid, ghosts, static_cast<std::int64_t>(n) - fluid - ghosts};
}
}  // namespace

// Runs each boundary condition in turn and checks what it says it did to the
// points against what the store shows: a condition may add ghosts, turn ghosts
// into fluid and back, and remove ghosts, but it may not make or lose fluid
// unseen. The counts after one condition are those before the next.
void Simulation::call_boundaries(const char* phase, void (BoundaryCondition::*call)(StepContext&)) {
    KindCounts before = count_kinds(particles_);
    for (std::size_t k = 0; k < boundaries_.size(); ++k) {
        StepContext c = context();
        call_plugin(boundary_origins_[k], site(phase), [&] { (boundaries_[k].get()->*call)(c); });
        const PointLedger& l = c.ledger;
        const KindCounts after = count_kinds(particles_);
        if (after.fluid - before.fluid != l.to_fluid - l.to_ghost ||
            after.ghosts - before.ghosts != l.spawned + l.to_ghost - l.to_fluid - l.removed ||
            after.others != before.others)
            throw_plugin_fault(
                boundary_origins_[k], site(phase), "broke the point balance",
                "it reported " + std::to_string(l.spawned) + " spawned, " +
                    std::to_string(l.to_fluid) + " ghosts to fluid, " + std::to_string(l.to_ghost) +
                    " fluid to ghosts, " + std::to_string(l.removed) +
                    " removed, but the fluid count went from " + std::to_string(before.fluid) +
                    " to " + std::to_string(after.fluid) + ", ghosts from " +
                    std::to_string(before.ghosts) + " to " + std::to_string(after.ghosts) +
                    " and other points from " + std::to_string(before.others) + " to " +
                    std::to_string(after.others));
        ledger_ += l;
        before = after;
    }
}

// Bins the points into cells and lists each point's neighbours once for the
// whole step. Every sort_every steps the store is first put into cell order,
// so that the pair loops find a point's neighbours close to it in memory (points
// added by boundaries go to the end, and the flow mixes the rest). The sort
// follows the step number, so a run restarted from a checkpoint sorts when the
// uninterrupted run would have.
void Simulation::find_neighbours() {
    if (!fluid_)
        return;
    PhaseTimer timer(clock_, "neighbour search");
    try {
        cells_.build(particles_, domain_, fluid_->table.radius());
        if (sort_every_ > 0 && step_ % sort_every_ == 0) {
            particles_.permute(cells_.cell_order());
            cells_.follow_cell_order();
        }
    } catch (const std::exception& e) {
        throw RunError(where() + "neighbour search failed: " + e.what());
    }
    // Rows only for the points whose sums some phase reads.
    std::array<bool, kind_count> rows{};
    rows[static_cast<int>(Kind::Fluid)] = true;
    rows[static_cast<int>(Kind::Wall)] = fluid_->walls_have_rows();
    rows[static_cast<int>(Kind::Rigid)] = !bodies_.empty();
    neighbours_.build(cells_, particles_, rows);
    interactions_ += neighbours_.pair_count();
}

void Simulation::compute_forces() {
    if (!fluid_)
        return;
    PhaseTimer timer(clock_, "fluid forces");
    update_pressure_checked(site("fluid forces"));
    if (fluid_->wall_density == WallDensity::Extrapolated)
        fluid_->wall_pressure.apply(particles_, neighbours_, fluid_->table, gravity_);
    compute_accelerations(particles_, neighbours_, fluid_->table, gravity_, fluid_->viscosity,
                          pair_terms_, fluid_->precision);
}

// DualSPHysics's variable step (JSphCpu::DtVariable), from the accelerations
// at t and this step's pairs: the force limit sqrt(h/|a|max) and the acoustic
// one h/(max(c0, 10|u|max) + h max_ij u_ij.r_ij/(r_ij^2 + eta^2)), times the
// Courant number, over the fluid (and wall) points. Taken after the forces and before
// anything that uses the step (controllers, bodies, kick, drift, the
// boundaries after integration; those before the forces saw the last step).
void Simulation::choose_time_step() {
    if (!cfl_steps_ || !fluid_) {
        dt_ = fixed_dt_;
        return;
    }
    PhaseTimer timer(clock_, "time step");
    const SpeedAndAcceleration largest = largest_speed_and_acceleration();
    const double h = fluid_->h, c0 = fluid_->sound_speed;
    const double u_max = largest.speed, a_max = largest.acceleration;
    const double rate = pair_terms_.separation_rate;
    const double by_force = a_max > 0 ? std::sqrt(h / a_max) : INFINITY;
    const double by_sound = h / (std::max(c0, 10 * u_max) + h * rate);
    const double dt = std::min(cfl_ * std::min(by_force, by_sound), fixed_dt_);
    auto state = [&] {
        std::ostringstream m;
        m << "|a|max = " << a_max << " m/s^2, |u|max = " << u_max
          << " m/s, max u_ij.r_ij/(r_ij^2 + eta^2) = " << rate << " 1/s";
        return m.str();
    };
    if (!std::isfinite(dt) || !(dt > 0))
        throw RunError(where() + "the CFL time step is " + Json(dt).dump() + " s (" + state() +
                       "); likely cause: the fluid blew up");
    if (first_cfl_dt_ == 0)
        first_cfl_dt_ = dt;
    else if (dt < 1e-3 * first_cfl_dt_)
        throw RunError(where() + "the CFL time step fell to " + Json(dt).dump() +
                       " s, below a thousandth of this run's first (" + Json(first_cfl_dt_).dump() +
                       " s): " + state() +
                       "; likely cause: the fluid is blowing up (points driven together, a "
                       "pressure spike at a wall or a body)");
    // The last step ends at /time/end (a benchmark runs past it: no cut there).
    const double left = end_time_ - time_;
    dt_ = left > 0 && left < dt ? left : dt;
}

void Simulation::compute_body_loads() {
    if (bodies_.empty())
        return;
    PhaseTimer timer(clock_, "body loads");
    compute_fluid_loads(particles_, neighbours_, fluid_->table, pair_terms_.pressure_over_density2,
                        bodies_, gravity_, fluid_->spacing);
    compute_wall_contact(particles_, domain_, bodies_, fluid_->spacing, dt_);
    for (auto& b : bodies_) {
        b.total_loads = b.fluid_loads;
        b.total_loads.force += b.contact_loads.force;
        b.total_loads.torque += b.contact_loads.torque;
        // The weight acts once, at the centre of mass (the literal reading has it in f_i instead).
        if (b.force_reading == ForceReading::Pressure)
            b.total_loads.force += b.state.mass * gravity_;
    }
}

void Simulation::update_controllers() {
    bool any = false;
    for (const auto& b : bodies_)
        any = any || b.controller;
    if (!any)
        return;
    PhaseTimer timer(clock_, "controllers");
    for (auto& b : bodies_) {
        b.point_forces.clear();
        if (!b.controller || !b.free_at(time_))
            continue;  // a held body is not controlled
        const CallSite here = site("controllers");
        b.point_forces = call_plugin(b.controller_origin, here,
                                     [&] { return b.controller->update(b.state, time_, dt_); });
        // A NaN force would reach the body, then its points, then the fluid,
        // and be reported steps later as the fluid's blow-up.
        if (const std::size_t k = first_non_finite(b.point_forces); k < b.point_forces.size())
            throw_plugin_fault(b.controller_origin, here, "returned a non-finite value",
                               "force " + std::to_string(k) + " of body '" + b.name + "' is " +
                                   format_vector(b.point_forces[k].force) +
                                   " N at the body point " +
                                   format_vector(b.point_forces[k].body_point));
        for (const auto& pf : b.point_forces) {
            b.total_loads.force += pf.force;
            b.total_loads.torque += (b.state.orientation * pf.body_point).cross(pf.force);
        }
        // The paper's error is a mean over every controlled step, so it is taken here.
        const auto report = call_plugin(b.controller_origin, site("controllers (report)"),
                                        [&] { return b.controller->report(); });
        if (const auto it = report.find("tracking_error"); it != report.end()) {
            if (!std::isfinite(it->second))
                throw_plugin_fault(
                    b.controller_origin, here, "returned a non-finite value",
                    "tracking_error = " + format_number(it->second) + " in its report");
            b.tracking_error_sum += std::abs(it->second);
            ++b.tracking_steps;
        }
    }
}

void Simulation::integrate_bodies() {
    if (bodies_.empty())
        return;
    PhaseTimer timer(clock_, "rigid integration");
    std::vector<Eigen::Matrix3d> orientation(bodies_.size());
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
        RigidBody& b = bodies_[k];
        orientation[k] = b.state.orientation;
        if (!b.moves_at(time_))
            continue;  // held: points stay put with zero velocity
        const bool partly_held = b.partly_held_at(time_);
        RigidLoads loads = b.total_loads;
        if (partly_held)  // held directions feel nothing (the hold takes it up)
            for (int d = 0; d < 3; ++d) {
                if (!b.translates_at(time_, d))
                    loads.force[d] = 0;
                if (!b.turns_at(time_, d))
                    loads.torque[d] = 0;
            }
        // Loads that are not finite come from the fluid (the controller's
        // forces were checked): the integrator is not to blame for what it does with them.
        if (!loads.force.allFinite() || !loads.torque.allFinite())
            throw RunError(where() + "the loads on body '" + b.name + "' are not finite (force " +
                           format_vector(loads.force) + " N, torque " +
                           format_vector(loads.torque) + " N m; from the fluid: force " +
                           format_vector(b.fluid_loads.force) +
                           " N); likely cause: the fluid blew up, the time step " +
                           Json(dt_).dump() + " s may be too long");
        if (b.started && previous_dt_ != dt_)
            move_half_step_velocities(b.state, loads, previous_dt_, dt_);
        const CallSite here = site("rigid integration");
        b.report = call_plugin(b.integrator_origin, here,
                               [&] { return b.integrator->step(b.state, loads, dt_, !b.started); });
        if (const std::string bad = non_finite_members(b.state); !bad.empty())
            throw_plugin_fault(b.integrator_origin, here, "returned a non-finite value",
                               "a state of body '" + b.name + "' that is not finite (" + bad +
                                   ") from finite loads (force " + format_vector(loads.force) +
                                   " N, torque " + format_vector(loads.torque) +
                                   " N m); the time step " + Json(dt_).dump() +
                                   " s may be too long for them");
        b.started = true;
        if (partly_held)
            hold_in_place(b);
        if (!b.report.converged)
            ++b.unconverged_steps;
    }
    set_half_step_velocities(particles_, bodies_, orientation, time_);
}

// A partly held body keeps its held translations where they were and its held
// rotations at rest. With torque only about free axes it turns only about them
// as long as those are principal axes (a level board pitching about x); the
// angular velocity is projected anyway so that rounding cannot start a spin.
void Simulation::hold_in_place(RigidBody& b) {
    RigidBodyState& s = b.state;
    for (int d = 0; d < 3; ++d)
        if (!b.translates_at(time_, d)) {
            s.position[d] = b.held_position[d];
            s.velocity[d] = s.velocity_half[d] = 0;
        }
    Eigen::Vector3d w = s.angular_velocity;
    for (int d = 0; d < 3; ++d)
        if (!b.turns_at(time_, d))
            w[d] = 0;
    s.angular_velocity = w;
    // Body-frame half-step angular velocity, projected the same way in the space frame.
    Eigen::Vector3d w_half = s.orientation * s.angular_velocity_body_half;
    for (int d = 0; d < 3; ++d)
        if (!b.turns_at(time_, d))
            w_half[d] = 0;
    s.angular_velocity_body_half = s.orientation.transpose() * w_half;
}

void Simulation::kick_velocities() {
    if (!fluid_)
        return;
    PhaseTimer timer(clock_, "integration");
    kick(particles_, previous_dt_, dt_, step_ == 0);
}

void Simulation::compute_density_rates() {
    if (!fluid_)
        return;
    PhaseTimer timer(clock_, "continuity");
    DensityDiffusion diffusion = fluid_->diffusion;
    if (diffusion.type == DensityDiffusion::Type::Fourtakas) {
        // Each point's hydrostatic density gradient per unit of gravity, rho / c^2(rho).
        const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles_.size());
        hydrostatic_gradient_.resize(particles_.size());
        const double* rho = particles_.scalar(field::density);
        const EquationOfStateTable& eos = fluid_->eos_table;
        double* k = hydrostatic_gradient_.data();
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i)
            k[i] = rho[i] / eos.slope_at(rho[i]);
        diffusion.hydrostatic_gradient = k;
    }
    swell::compute_density_rates(particles_, neighbours_, fluid_->table,
                                 fluid_->walls_by_continuity(), pair_terms_, diffusion);
}

void Simulation::drift() {
    if (!fluid_)
        return;
    PhaseTimer timer(clock_, "integration");
    swell::drift(particles_, dt_);
    crossings_.count(particles_, domain_, dt_);  // before the periodic axes wrap
    if (!bodies_.empty())
        move_rigid_points(particles_, bodies_, time_);
}

void Simulation::apply_boundaries_after_integration() {
    if (boundaries_.empty())
        return;
    PhaseTimer timer(clock_, "boundaries");
    call_boundaries("boundaries (after integration)", &BoundaryCondition::after_integration);
}

void Simulation::check_health() {
    check_bodies_inside();
    if (!fluid_)
        return;
    PhaseTimer timer(clock_, "health checks");
    const int dim = particles_.dimension();
    const ConstVectorColumns x = particles_.vector(field::position);
    const ConstVectorColumns u = particles_.vector(field::velocity);
    const double* rho = particles_.scalar(field::density);
    const Kind* kind = particles_.kind();
    const double rho0 = fluid_->rest_density;

    auto fail = [&](std::size_t i, const std::string& what) {
        std::ostringstream m;
        m << "run stopped at step " << step_ << ", t = " << time_ << " s: " << to_string(kind[i])
          << " point " << particles_.id()[i] << " at (";
        for (int d = 0; d < dim; ++d)
            m << (d ? ", " : "") << x.c[d][i];
        m << "): " << what;
        // Name the likely cause: a step over the stability limits is the usual one.
        const StepLimits limits = step_limits();
        const double limit = std::min(limits.acoustic, limits.force);
        if (std::isfinite(limit) && dt_ > limit)
            m << "; likely cause: the time step " << dt_ << " s exceeds the stability limit "
              << limit << " s (" << limits.text << ")";
        else
            m << "; likely cause: a pressure wave from the initial state or boundaries too close "
                 "to "
                 "the fluid (the time step "
              << dt_ << " s is within the limits: " << limits.text << ")";
        throw RunError(m.str());
    };

    // What, if anything, is wrong with point i, in the order the checks are reported.
    enum class Problem { none, not_finite, too_dense, too_light, outside };
    auto problem = [&](std::size_t i) {
        if (kind[i] != Kind::Fluid && kind[i] != Kind::Wall)
            return Problem::none;
        bool finite = std::isfinite(rho[i]);
        for (int d = 0; d < dim; ++d)
            finite = finite && std::isfinite(x.c[d][i]) && std::isfinite(u.c[d][i]);
        if (!finite)
            return Problem::not_finite;
        const double ratio = rho[i] / rho0;
        if (ratio > max_density_ratio_)
            return Problem::too_dense;
        if (ratio < min_density_ratio_)
            return Problem::too_light;
        if (!domain_open_ && kind[i] == Kind::Fluid) {
            Eigen::Vector3d p = Eigen::Vector3d::Zero();
            for (int d = 0; d < dim; ++d)
                p[d] = x.c[d][i];
            if (!domain_.contains(p))
                return Problem::outside;
        }
        return Problem::none;
    };

    // Every point is healthy in almost every step: the threads only look for
    // the first one that is not (the same point whatever their number).
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles_.size());
    std::ptrdiff_t first_bad = n;
#pragma omp parallel for schedule(static) reduction(min : first_bad)
    for (std::ptrdiff_t i = 0; i < n; ++i)
        if (problem(static_cast<std::size_t>(i)) != Problem::none)
            first_bad = std::min(first_bad, i);
    if (first_bad == n)
        return;

    const std::size_t i = static_cast<std::size_t>(first_bad);
    const double ratio = rho[i] / rho0;
    std::string what;
    switch (problem(i)) {
        case Problem::not_finite:
            what = "position, velocity or density is not finite (NaN or Inf)";
            break;
        case Problem::too_dense:
            what = "density ratio rho/rho0 = " + Json(ratio).dump() +
                   " above /checks/max_density_ratio " + Json(max_density_ratio_).dump();
            break;
        case Problem::too_light:
            what = "density ratio rho/rho0 = " + Json(ratio).dump() +
                   " below /checks/min_density_ratio " + Json(min_density_ratio_).dump();
            break;
        case Problem::outside:
            what =
                "the point left the closed domain (no boundary condition of the scene lets points "
                "out)";
            break;
        case Problem::none:
            break;
    }
    fail(i, what);
}

// A body whose centre of mass has left the domain across a face that does
// not wrap has left the scene: nothing there holds or moves it (it fell
// through a floor, or was flung out), and what it reports is meaningless.
void Simulation::check_bodies_inside() const {
    for (const RigidBody& b : bodies_) {
        const Eigen::Vector3d& x = b.state.position;
        for (int d = 0; d < domain_.dimension; ++d) {
            if (domain_.periodic[d] || (x[d] >= domain_.min[d] && x[d] <= domain_.max[d]))
                continue;
            const bool below = !(x[d] >= domain_.min[d]);
            const char axis = static_cast<char>('x' + d);
            throw RunError(where() + "body '" + b.name +
                           "' left the domain: its centre of mass is at " + format_vector(x) +
                           " m, " + (below ? "below " : "above ") + axis + " = " +
                           format_number(below ? domain_.min[d] : domain_.max[d]) + " (velocity " +
                           format_vector(b.state.velocity) +
                           " m/s); likely cause: nothing held it (a controller or "
                           "its forces drove it out, or no wall stands there)");
        }
    }
}

}  // namespace swell
