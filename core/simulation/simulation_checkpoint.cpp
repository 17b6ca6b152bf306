// What a checkpoint holds, and putting it back. The whole state: every point
// of every kind with every field, the bodies (state, counters, their plugins'
// states), the boundaries' states, time, step and the point balance; the
// header also keeps the resolved scene that made it. Restoring it into a
// simulation built from a compatible scene continues the run exactly as if it
// had not stopped (same binary, same threads).
#include <cstring>

#include "errors.hpp"
#include "simulation/checkpoint_file.hpp"
#include "simulation/simulation.hpp"
#include "swell/version.hpp"

namespace swell {

namespace {
template <class T>
std::string bytes_of(const std::vector<T>& values) {
    std::string out(values.size() * sizeof(T), '\0');
    if (!values.empty())
        std::memcpy(out.data(), values.data(), out.size());
    return out;
}

template <class T>
std::vector<T> values_of(const std::string& bytes, std::size_t count, const std::string& what) {
    if (bytes.size() != count * sizeof(T))
        throw InputError("the checkpoint's block '" + what + "' has " +
                         std::to_string(bytes.size()) + " bytes, expected " +
                         std::to_string(count * sizeof(T)));
    std::vector<T> out(count);
    if (count > 0)
        std::memcpy(out.data(), bytes.data(), bytes.size());
    return out;
}

Json to_json(const Eigen::Vector3d& v) {
    return Json::array({v[0], v[1], v[2]});
}
Json to_json(const Eigen::Matrix3d& m) {
    Json a = Json::array();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            a.push_back(m(r, c));
    return a;
}
Eigen::Vector3d vector_from(const Json& j) {
    return Eigen::Vector3d(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}
Eigen::Matrix3d matrix_from(const Json& j) {
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m(r, c) = j[3 * r + c].get<double>();
    return m;
}
}  // namespace

void Simulation::write_checkpoint(const std::filesystem::path& file, const Json& scene,
                                  const Json& run) const {
    CheckpointContents c;
    Json& h = c.header;
    h["swell_version"] = SWELL_SDK_VERSION_STRING;
    h["scene"] = scene;
    h["time"] = time_;
    h["step"] = step_;
    h["time_step"] = previous_dt_;  // the last step taken, which the next kick needs
    h["dimension"] = particles_.dimension();
    h["points"] = particles_.size();
    h["next_id"] = particles_.next_id();
    h["point_ledger"] = {{"spawned", ledger_.spawned},
                         {"to_fluid", ledger_.to_fluid},
                         {"to_ghost", ledger_.to_ghost},
                         {"removed", ledger_.removed}};
    h["wall_crossings"] = crossings_.crossed();
    h["wall_held_back"] = crossings_.held_back();
    // A plugin's state is its own: whatever it throws is its fault, named as such.
    const CallSite saving = site("saving a checkpoint");
    auto state_of = [&](const PluginObject& object, const PluginOrigin& who) {
        return call_plugin(who, saving, [&] { return object.save_state(); });
    };
    if (fluid_)
        h["fluid"] = {{"spacing", fluid_->spacing},
                      {"smoothing_length", fluid_->h},
                      {"kernel", state_of(*fluid_->kernel, fluid_->kernel_origin)},
                      {"eos", state_of(*fluid_->eos, fluid_->eos_origin)}};

    std::vector<std::uint8_t> kinds(particles_.size());
    for (std::size_t i = 0; i < kinds.size(); ++i)
        kinds[i] = static_cast<std::uint8_t>(particles_.kind()[i]);
    c.blobs.emplace_back("kinds", bytes_of(kinds));
    c.blobs.emplace_back("ids", bytes_of(std::vector<std::uint64_t>(
                                    particles_.id(), particles_.id() + particles_.size())));
    h["columns"] = Json::array();
    for (const auto& [name, column] : particles_.columns()) {
        h["columns"].push_back({{"name", name}, {"initial", column.initial}});
        c.blobs.emplace_back("column " + name, bytes_of(column.values));
    }

    h["bodies"] = Json::array();
    for (const RigidBody& b : bodies_) {
        const RigidBodyState& s = b.state;
        h["bodies"].push_back(
            {{"name", b.name},
             {"mass", s.mass},
             {"principal_inertia", to_json(s.principal_inertia)},
             {"position", to_json(s.position)},
             {"velocity", to_json(s.velocity)},
             {"velocity_half", to_json(s.velocity_half)},
             {"orientation", to_json(s.orientation)},
             {"angular_velocity", to_json(s.angular_velocity)},
             {"angular_velocity_body_half", to_json(s.angular_velocity_body_half)},
             {"initial_orientation", to_json(b.initial_orientation)},
             {"started", b.started},
             {"unconverged_steps", b.unconverged_steps},
             {"tracking_error_sum", b.tracking_error_sum},
             {"tracking_steps", b.tracking_steps},
             {"integrator", state_of(*b.integrator, b.integrator_origin)},
             {"controller", b.controller ? state_of(*b.controller, b.controller_origin) : Json()}});
    }
    h["boundaries"] = Json::array();
    for (std::size_t k = 0; k < boundaries_.size(); ++k)
        h["boundaries"].push_back({{"label", boundary_label(k)},
                                   {"state", state_of(*boundaries_[k], boundary_origins_[k])}});
    if (!run.is_null())
        h["run"] = run;
    write_checkpoint_file(file, c);
}

// What restoring one checkpoint needs at every step: its name for messages,
// and the call site a plugin that refuses its saved state is named at.
struct Simulation::CheckpointRestoring {
    std::string name;
    std::string phase = "restoring checkpoint " + name;

    InputError refuse(const std::string& why) const {
        return InputError("checkpoint " + name + " does not fit this scene: " + why);
    }
    void plugin(PluginObject& object, const PluginOrigin& who, const Json& state) const {
        call_plugin(who, CallSite::setup(phase.c_str()), [&] { object.restore_state(state); });
    }
};

void Simulation::restore_checkpoint(const CheckpointContents& c, const std::string& name,
                                    Restored as) {
    const CheckpointRestoring restoring{name};
    try {
        check_checkpoint_fits(c.header, restoring);
        restore_points(c, restoring);
        restore_clock(c.header, restoring);
        restore_counts(c.header, as, restoring);
        if (fluid_) {
            restoring.plugin(*fluid_->kernel, fluid_->kernel_origin,
                             c.header["fluid"].at("kernel"));
            restoring.plugin(*fluid_->eos, fluid_->eos_origin, c.header["fluid"].at("eos"));
        }
        restore_bodies(c.header.at("bodies"), as, restoring);
        const Json& boundaries = c.header.at("boundaries");
        for (std::size_t k = 0; k < boundaries_.size(); ++k)
            restoring.plugin(*boundaries_[k], boundary_origins_[k], boundaries[k].at("state"));
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError("checkpoint " + name + ": malformed contents (" + e.what() + ")");
    }
}

// Nothing is changed until the checkpoint is known to fit: the same
// dimension, spacing, point fields, bodies and boundary conditions.
void Simulation::check_checkpoint_fits(const Json& h, const CheckpointRestoring& r) const {
    if (h.at("dimension").get<int>() != particles_.dimension())
        throw r.refuse("it is " + h["dimension"].dump() + "D, the scene " +
                       std::to_string(particles_.dimension()) + "D");
    if (fluid_ && (!h.contains("fluid") || h["fluid"]["spacing"].get<double>() != fluid_->spacing ||
                   h["fluid"]["smoothing_length"].get<double>() != fluid_->h))
        throw r.refuse(
            "the fluid's spacing or smoothing length differs (the points' masses "
            "and lattice come from the checkpoint)");
    // The same fields, so every phase finds what it declared.
    std::vector<std::string> mine, theirs;
    for (const auto& [n, col] : particles_.columns())
        mine.push_back(n);
    for (const auto& col : h.at("columns"))
        theirs.push_back(col.at("name").get<std::string>());
    if (mine != theirs) {
        std::string a, b;
        for (const auto& n : mine)
            a += (a.empty() ? "" : ", ") + n;
        for (const auto& n : theirs)
            b += (b.empty() ? "" : ", ") + n;
        throw r.refuse("the scene's point fields are [" + a + "], the checkpoint's [" + b + "]");
    }
    const Json& bodies = h.at("bodies");
    if (bodies.size() != bodies_.size())
        throw r.refuse("it has " + std::to_string(bodies.size()) + " bodies, the scene " +
                       std::to_string(bodies_.size()));
    for (std::size_t k = 0; k < bodies_.size(); ++k)
        if (bodies[k].at("name").get<std::string>() != bodies_[k].name)
            throw r.refuse("body " + std::to_string(k) + " is '" +
                           bodies[k]["name"].get<std::string>() + "' there, '" + bodies_[k].name +
                           "' here");
    const Json& boundaries = h.at("boundaries");
    if (boundaries.size() != boundaries_.size())
        throw r.refuse("it has " + std::to_string(boundaries.size()) +
                       " boundary conditions, the scene " + std::to_string(boundaries_.size()));
    for (std::size_t k = 0; k < boundaries_.size(); ++k)
        if (boundaries[k].at("label").get<std::string>() != boundary_label(k))
            throw r.refuse("boundary condition " + std::to_string(k) + " is " +
                           boundaries[k]["label"].get<std::string>() + " there, " +
                           boundary_label(k) + " here");
}

// Every point of every kind, with its id and every field.
void Simulation::restore_points(const CheckpointContents& c, const CheckpointRestoring& r) {
    const Json& h = c.header;
    const std::size_t n = h.at("points").get<std::size_t>();
    const auto kinds_raw = values_of<std::uint8_t>(c.blob("kinds"), n, "kinds");
    std::vector<Kind> kinds(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (kinds_raw[i] >= kind_count)
            throw r.refuse("point " + std::to_string(i) + " has an unknown kind " +
                           std::to_string(kinds_raw[i]));
        kinds[i] = static_cast<Kind>(kinds_raw[i]);
    }
    auto ids = values_of<std::uint64_t>(c.blob("ids"), n, "ids");
    std::map<std::string, ParticleStore::Column> columns;
    for (const auto& col : h["columns"]) {
        const std::string field = col["name"].get<std::string>();
        ParticleStore::Column& out = columns[field];
        out.initial = col.at("initial").get<double>();
        out.values = values_of<double>(c.blob("column " + field), n, "column " + field);
    }
    particles_.restore(std::move(kinds), std::move(ids), h.at("next_id").get<std::uint64_t>(),
                       std::move(columns));
}

// Time, step, and the step that brought the state to its time: the next
// kick starts from half of it (a run continued under a step of its own, fixed
// or CFL, moves its half-step velocities the way a changing step does).
void Simulation::restore_clock(const Json& h, const CheckpointRestoring& r) {
    time_ = h.at("time").get<double>();
    step_ = h.at("step").get<std::int64_t>();
    const double saved_dt = h.at("time_step").get<double>();
    if (!(saved_dt > 0) || !std::isfinite(saved_dt))
        throw r.refuse("its time step is " + Json(saved_dt).dump() + ", not a positive number");
    previous_dt_ = saved_dt;
    dt_ = cfl_steps_ ? saved_dt : fixed_dt_;
    first_cfl_dt_ = 0;
    const bool whole_steps = time_ == static_cast<double>(step_) * fixed_dt_;
    origin_step_ = whole_steps ? 0 : step_;
    origin_time_ = whole_steps ? 0.0 : time_;
}

// The boundaries' point balance, and the walls' crossings: leaks are counted
// per run, as the tracking error is, so from 0 after --from.
void Simulation::restore_counts(const Json& h, Restored as, const CheckpointRestoring& r) {
    const Json& l = h.at("point_ledger");
    ledger_ = PointLedger{l.at("spawned"), l.at("to_fluid"), l.at("to_ghost"), l.at("removed")};
    const auto crossed = h.at("wall_crossings").get<std::vector<std::int64_t>>();
    const auto held_back = h.at("wall_held_back").get<std::vector<std::int64_t>>();
    if (crossed.size() != crossings_.names().size() || held_back.size() != crossed.size())
        throw r.refuse("it counts crossings of " + std::to_string(crossed.size()) +
                       " walls, the scene has " + std::to_string(crossings_.names().size()));
    if (as == Restored::continued)
        crossings_.restore(crossed, held_back);
}

// Each body's state, counters and plugins' states.
void Simulation::restore_bodies(const Json& bodies, Restored as, const CheckpointRestoring& r) {
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
        const Json& j = bodies[k];
        RigidBody& b = bodies_[k];
        RigidBodyState& s = b.state;
        s.mass = j.at("mass");
        s.principal_inertia = vector_from(j.at("principal_inertia"));
        s.position = vector_from(j.at("position"));
        s.velocity = vector_from(j.at("velocity"));
        s.velocity_half = vector_from(j.at("velocity_half"));
        s.orientation = matrix_from(j.at("orientation"));
        s.angular_velocity = vector_from(j.at("angular_velocity"));
        s.angular_velocity_body_half = vector_from(j.at("angular_velocity_body_half"));
        b.initial_orientation = matrix_from(j.at("initial_orientation"));
        b.started = j.at("started");
        b.unconverged_steps = j.at("unconverged_steps");
        if (as == Restored::continued) {
            b.tracking_error_sum = j.at("tracking_error_sum");
            b.tracking_steps = j.at("tracking_steps");
        }
        r.plugin(*b.integrator, b.integrator_origin, j.at("integrator"));
        // A body still held has a controller that never ran: the scene's
        // controller starts fresh (a sweep over its parameters starts from
        // one relaxed state); one that ran continues where it was.
        if (b.controller && b.started && !j.at("controller").is_null())
            r.plugin(*b.controller, b.controller_origin, j["controller"]);
    }
}

}  // namespace swell
