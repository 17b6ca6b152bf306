// A simulation: the particle store, the models the scene named, and the time
// loop that advances them. Simulation::step() in time_loop.cpp is the whole
// algorithm of one step, phase by phase.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fluid/fluid_rates.hpp"
#include "fluid/kernel_table.hpp"
#include "neighbors/neighbour_list.hpp"
#include "plugin/plugin_fault.hpp"
#include "rigid/rigid_body.hpp"
#include "scene/scene_loader.hpp"
#include "simulation/checkpoint_file.hpp"
#include "simulation/scene_settings.hpp"
#include "swell/boundary_condition.hpp"
#include "swell/domain.hpp"
#include "swell/equation_of_state.hpp"
#include "swell/kernel.hpp"
#include "swell/particle_store.hpp"
#include "walls/extrapolated_wall_pressure.hpp"
#include "walls/wall_crossings.hpp"

namespace swell {

// The fluid's models and constants; absent when the scene has no /fluid.
struct FluidModel {
    std::unique_ptr<Kernel> kernel;
    std::unique_ptr<EquationOfState> eos;
    PluginOrigin kernel_origin, eos_origin;  // who they are, for messages about their faults
    KernelTable table;
    double rest_density = 0, spacing = 0, h = 0, point_mass = 0;
    double sound_speed = 0;         // the eos's, asked once at set-up
    ArtificialViscosity viscosity;  // alpha = 0 unless the scene asks for it
    DensityDiffusion diffusion;     // none unless the scene asks for it
    WallDensity wall_density{};     // /fluid/wall_density
    // The eos sampled, when extrapolated walls or Fourtakas's diffusion need it.
    EquationOfStateTable eos_table;
    ExtrapolatedWallPressure wall_pressure;  // set up for WallDensity::Extrapolated
    bool walls_by_continuity() const { return wall_density == WallDensity::Continuity; }
    // Whether the walls have rows in the neighbour list (some phase sums over their neighbours).
    bool walls_have_rows() const { return wall_density != WallDensity::Rest; }
    Precision precision = Precision::Double;  // /fluid/precision: of the pair sums
};

// Wall time spent in each named phase of the loop.
class PhaseClock {
  public:
    void add(const std::string& phase, double seconds) { seconds_[phase] += seconds; }
    const std::map<std::string, double>& seconds() const { return seconds_; }

  private:
    std::map<std::string, double> seconds_;
};

class Simulation {
  public:
    // Builds the store and every model the scene names, and nothing else.
    // Throws InputError (the scene or a plugin is wrong).
    explicit Simulation(LoadedScene& scene);
    // Not copied or moved: the extrapolated walls keep a pointer to the
    // fluid model's equation-of-state table.
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    // Checkpoints (simulation_checkpoint.cpp): the whole state, with the
    // resolved scene that made it and, for a run's rolling checkpoints, the
    // runner's record of its outputs (`run`, kept in the header as is);
    // restoring needs a simulation built from a compatible scene and throws
    // InputError otherwise.
    void write_checkpoint(const std::filesystem::path& file, const Json& scene,
                          const Json& run = Json()) const;
    // What the restored state counts as: `fresh` (--from: a new run from that
    // state; the bodies' tracking-error sums start at 0) or `continued`
    // (--resume: the same run goes on, and so do its sums).
    enum class Restored { fresh, continued };
    void restore_checkpoint(const CheckpointContents& contents, const std::string& name,
                            Restored as = Restored::fresh);

    // Advances by one time step. Throws RunError when the state blows up.
    void step();
    bool finished() const { return time_ >= end_time_ - 1e-12 * end_time_; }

    double time() const { return time_; }
    // The last step taken, or the one being taken (step_rule "cfl" changes it).
    double time_step() const { return dt_; }
    bool adaptive_steps() const { return cfl_steps_; }
    // /time/step: every step's length, or under step_rule "cfl" the longest allowed.
    double scene_time_step() const { return fixed_dt_; }
    double end_time() const { return end_time_; }
    std::int64_t steps() const { return step_; }
    const ParticleStore& particles() const { return particles_; }
    ParticleStore& particles() { return particles_; }
    const Domain& domain() const { return domain_; }
    const std::optional<FluidModel>& fluid() const { return fluid_; }
    const PhaseClock& clock() const { return clock_; }
    // Neighbour pairs listed over the steps run so far (each point's
    // neighbours within the support, summed over the points with sums).
    std::uint64_t interactions() const { return interactions_; }
    const std::vector<RigidBody>& bodies() const { return bodies_; }
    // What the boundary conditions did to the points since t = 0 (checked every call).
    const PointLedger& point_ledger() const { return ledger_; }
    // The fluid points that crossed into each wall since t = 0 (leaks).
    const WallCrossings& wall_crossings() const { return crossings_; }
    // The names of the phases this scene runs, in loop order.
    const std::vector<std::string>& phases() const { return phases_; }

    // Time-step limits from the current state (docs/method.md, sections 2.2 and 2.3):
    // acoustic 0.5 h / (c + |u|max) (from the stability map) and force
    // 0.25 sqrt(h / |a|max).
    struct StepLimits {
        double acoustic = 0, force = 0;
        std::string text;  // how they were computed, for messages
    };
    StepLimits step_limits() const;
    // |u|max and |a|max over the fluid and wall points (a wall's a is 0;
    // its u, a prescribed velocity, counts): what both the limits above and
    // the CFL step read.
    struct SpeedAndAcceleration {
        double speed = 0, acceleration = 0;
    };
    SpeedAndAcceleration largest_speed_and_acceleration() const;

    // Diagnostics over the fluid points.
    double kinetic_energy() const;
    double total_mass() const;
    double max_density_deviation() const;   // max |rho/rho0 - 1| over fluid points
    double mean_density_deviation() const;  // mean |rho/rho0 - 1| over fluid points

  private:
    // The steps of restoring a checkpoint, in order (simulation_checkpoint.cpp).
    struct CheckpointRestoring;
    void check_checkpoint_fits(const Json& header, const CheckpointRestoring& r) const;
    void restore_points(const CheckpointContents& contents, const CheckpointRestoring& r);
    void restore_clock(const Json& header, const CheckpointRestoring& r);
    void restore_counts(const Json& header, Restored as, const CheckpointRestoring& r);
    void restore_bodies(const Json& bodies, Restored as, const CheckpointRestoring& r);

    StepContext context();
    // "step N, t = T s: ", the start of every message about the run's state.
    std::string where() const;
    // The steps of building one, in the constructor's order.
    FluidModel make_fluid_model(LoadedScene& scene, const FluidSettings& settings,
                                PluginContext& context) const;
    void place_points(LoadedScene& scene, const SceneSettings& settings,
                      const PluginContext& context);
    void set_up_boundaries(LoadedScene& scene, std::size_t count, const PluginContext& context);
    void list_phases();

    void add_points_with_velocity(const std::vector<Eigen::Vector3d>& points, Kind kind,
                                  const Eigen::Vector3d& velocity);
    void add_tank_points(const TankSettings& tank, const std::string& name);
    void add_body(LoadedScene& scene, const BodySettings& settings, std::size_t index,
                  const PluginContext& context);
    void set_hydrostatic_density(const Eigen::Vector3d& surface, const SceneSource& source);
    // Pressure from density through the eos, which must return a finite
    // pressure for every point; a fault is reported as the eos's at `site`.
    void update_pressure_checked(const CallSite& site);
    // "/boundaries/1 (inflow)": how checkpoints name a boundary condition.
    std::string boundary_label(std::size_t k) const {
        return boundary_origins_[k].pointer + " (" + boundary_origins_[k].type + ")";
    }
    // The site of a plugin call in `phase` of the step being run.
    CallSite site(const char* phase) const { return CallSite::run(phase, step_, time_); }
    void add_box_points(const SceneSource& source, const PointBox& box, Kind kind,
                        const std::string& pointer);

    // The phases of one step (time_loop.cpp).
    void apply_boundaries_before_forces();
    void find_neighbours();
    void compute_forces();
    void choose_time_step();
    void compute_body_loads();
    void update_controllers();
    void integrate_bodies();
    void hold_in_place(RigidBody& body);
    void kick_velocities();
    void compute_density_rates();
    void drift();
    void apply_boundaries_after_integration();
    void advance_clock();
    void call_boundaries(const char* phase, void (BoundaryCondition::*call)(StepContext&));
    void check_health();
    void check_bodies_inside() const;

    ParticleStore particles_;
    Domain domain_;
    Eigen::Vector3d gravity_ = Eigen::Vector3d::Zero();
    std::optional<FluidModel> fluid_;
    std::vector<std::unique_ptr<BoundaryCondition>> boundaries_;
    std::vector<PluginOrigin> boundary_origins_;  // who each is, for messages and checkpoints
    PointLedger ledger_;                          // the boundaries' running point balance
    WallCrossings crossings_;
    std::vector<RigidBody> bodies_;
    std::vector<std::string> phases_;
    CellList cells_;
    NeighbourList neighbours_;
    PairTerms pair_terms_;
    std::vector<double> hydrostatic_gradient_;  // rho / c^2 per point, for Fourtakas's diffusion
    int sort_every_ = 0;  // /performance/sort_every: steps between sorts into cell order; 0 = never
    std::uint64_t interactions_ = 0;
    PhaseClock clock_;
    double dt_ = 0, end_time_ = 0, time_ = 0;
    std::int64_t step_ = 0;
    // /time/step_rule "cfl": each step from the state, no longer than fixed_dt_.
    bool cfl_steps_ = false;
    double cfl_ = 0, fixed_dt_ = 0;
    double previous_dt_ = 0;   // the step that brought the points to time_
    double first_cfl_dt_ = 0;  // this run's first CFL step, against which a collapse is judged
    // A fixed step's time is origin + (step - origin step) tau, not a running
    // sum, so that t = 1.5 is hit exactly; the origin is (0, 0) unless a
    // checkpoint's time is not a whole number of these steps.
    std::int64_t origin_step_ = 0;
    double origin_time_ = 0;
    double min_density_ratio_ = 0, max_density_ratio_ = 0;  // /checks
    bool domain_open_ = false;
};

}  // namespace swell
