#include "piston_wavemaker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace swell::plugins {

PistonTheory piston_theory(double period, double depth, double gravity) {
    const double omega = 2 * std::numbers::pi / period;
    // omega^2 = g k tanh(k d): Newton's iteration from the deep-water root.
    double k = omega * omega / gravity;
    for (int i = 0; i < 100; ++i) {
        const double t = std::tanh(k * depth);
        const double f = gravity * k * t - omega * omega;
        const double df = gravity * (t + k * depth * (1 - t * t));
        const double next = k - f / df;
        if (std::abs(next - k) <= 1e-14 * k) {
            k = next;
            break;
        }
        k = next;
    }
    PistonTheory p;
    p.wave_number = k;
    p.wave_length = 2 * std::numbers::pi / k;
    p.phase_speed = omega / k;
    const double kd2 = 2 * k * depth;
    p.height_over_stroke = 2 * (std::cosh(kd2) - 1) / (std::sinh(kd2) + kd2);
    return p;
}

std::vector<ParameterSpec> PistonWavemaker::parameters() {
    std::vector<ParameterSpec> p = DomainFace::rectangle_parameters("the paddle");
    std::vector<ParameterSpec> own = {
        number("wave_height")
            .default_value(0.0)
            .at_least(0.0)
            .unit_of("m")
            .describe(
                "regular waves: the height H of the waves to make; the stroke follows from linear "
                "wavemaker theory (0: the motion comes from the table)"),
        number("period").default_value(1.0).greater_than(0.0).unit_of("s").describe(
            "regular waves: their period T"),
        number("depth").default_value(1.0).greater_than(0.0).unit_of("m").describe(
            "regular waves: the still-water depth d in front of the paddle, for the theory"),
        number_list("times")
            .default_value(Json::array())
            .unit_of("s")
            .describe("a table of the paddle's motion: increasing times (with displacements)"),
        number_list("displacements")
            .default_value(Json::array())
            .unit_of("m")
            .describe("the table's displacements into the domain, one per time, at least 0 (a "
                      "paddle behind its face would draw the water out of the domain); before "
                      "the first time the paddle is at the first, after the last at the last"),
        number("ramp").default_value(1.0).at_least(0.0).describe(
            "the motion eases in over this many periods (regular waves) or seconds (a table), "
            "by half a cosine"),
        integer("layers").default_value(0).at_least(0.0).describe(
            "rows of paddle points behind the face; 0: enough to cover the kernel's support"),
    };
    p.insert(p.end(), own.begin(), own.end());
    return p;
}

PistonWavemaker::PistonWavemaker(const Parameters& p, const PluginContext& context)
    : face_(DomainFace::of(p, context, type_name)),
      density_(context.rest_density),
      mass_(context.rest_density * std::pow(context.spacing, context.dimension)),
      spacing_(context.spacing),
      layers_(static_cast<int>(p.integer("layers"))),
      times_(p.numbers("times")),
      displacements_(p.numbers("displacements")) {
    std::string name = context.pointer.substr(1);
    std::replace(name.begin(), name.end(), '/', '_');  // "/boundaries/0" -> "boundaries_0"
    rest_field_ = "paddle_rest_" + name;
    if (layers_ == 0)
        layers_ = static_cast<int>(std::ceil(2.0 * context.smoothing_length / spacing_ - 1e-9));
    patch_.emplace(face_, p.vector3("min"), p.vector3("max"), spacing_, context.dimension);
    const double height = p.number("wave_height");
    if (height > 0 && !times_.empty())
        throw std::invalid_argument(
            "expected either regular waves (wave_height > 0) or a table (times and "
            "displacements), found both");
    if (height > 0) {
        const double gravity = context.gravity.norm();
        if (!(gravity > 0))
            throw std::invalid_argument("expected gravity for regular waves, found none");
        const double period = p.number("period");
        stroke_ = height / piston_theory(period, p.number("depth"), gravity).height_over_stroke;
        omega_ = 2 * std::numbers::pi / period;
        ramp_ = p.number("ramp") * period;
        return;
    }
    if (times_.empty())
        throw std::invalid_argument(
            "expected a motion: wave_height > 0, or a table of times and displacements");
    if (times_.size() != displacements_.size())
        throw std::invalid_argument("expected one displacement per time, found " +
                                    std::to_string(times_.size()) + " times and " +
                                    std::to_string(displacements_.size()) + " displacements");
    for (std::size_t k = 1; k < times_.size(); ++k)
        if (!(times_[k] > times_[k - 1]))
            throw std::invalid_argument("expected increasing times, found " +
                                        nlohmann::json(times_[k]).dump() + " after " +
                                        nlohmann::json(times_[k - 1]).dump());
    for (std::size_t k = 0; k < displacements_.size(); ++k)
        if (displacements_[k] < 0)
            throw std::invalid_argument(
                "expected displacements of at least 0 (the paddle moves from its face into the "
                "domain), found " +
                nlohmann::json(displacements_[k]).dump() +
                " at t = " + nlohmann::json(times_[k]).dump());
    ramp_ = p.number("ramp");
}

namespace {
// The ramp's factor at t and its time derivative: half a cosine from 0 to 1.
void ease(double t, double ramp, double& factor, double& rate) {
    if (ramp <= 0 || t >= ramp) {
        factor = 1, rate = 0;
    } else if (t <= 0) {
        factor = 0, rate = 0;
    } else {
        factor = 0.5 * (1 - std::cos(std::numbers::pi * t / ramp));
        rate = 0.5 * std::numbers::pi / ramp * std::sin(std::numbers::pi * t / ramp);
    }
}
}  // namespace

double PistonWavemaker::displacement(double t) const {
    double factor, rate;
    ease(t, ramp_, factor, rate);
    if (times_.empty())
        return factor * 0.5 * stroke_ * (1 - std::cos(omega_ * t));
    if (t <= times_.front())
        return factor * displacements_.front();
    if (t >= times_.back())
        return factor * displacements_.back();
    const auto k = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) -
                                            times_.begin());
    const double w = (t - times_[k - 1]) / (times_[k] - times_[k - 1]);
    return factor * (displacements_[k - 1] + w * (displacements_[k] - displacements_[k - 1]));
}

double PistonWavemaker::velocity(double t) const {
    double factor, rate;
    ease(t, ramp_, factor, rate);
    if (times_.empty())
        return 0.5 * stroke_ *
               (rate * (1 - std::cos(omega_ * t)) + factor * omega_ * std::sin(omega_ * t));
    double x = 0, slope = 0;
    if (t <= times_.front()) {
        x = displacements_.front();
    } else if (t >= times_.back()) {
        x = displacements_.back();
    } else {
        const auto k = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) -
                                                times_.begin());
        const double w = (t - times_[k - 1]) / (times_[k] - times_[k - 1]);
        x = displacements_[k - 1] + w * (displacements_[k] - displacements_[k - 1]);
        slope = (displacements_[k] - displacements_[k - 1]) / (times_[k] - times_[k - 1]);
    }
    return rate * x + factor * slope;
}

void PistonWavemaker::setup(ParticleStore& particles, Domain& domain) {
    patch_->check_on(domain);
    particles.check_room_for(patch_->points_in(layers_));
    particles.declare_scalar(rest_field_, std::numeric_limits<double>::quiet_NaN());
    for (int k = 0; k < layers_; ++k) {
        const auto row = patch_->row(domain, (k + 0.5) * spacing_);
        const std::size_t first =
            add_points(particles, row, Kind::Wall, Eigen::Vector3d::Zero(), density_, mass_);
        double* rest = particles.scalar(rest_field_);
        const double* x = particles.vector(field::position).c[face_.axis];
        for (std::size_t i = first; i < particles.size(); ++i)
            rest[i] = x[i];
    }
    // No wall region: the paddle moves, and the crossing checks hold boxes that stay put.
}

void PistonWavemaker::before_forces(StepContext& c) {
    const double along = face_.inward * displacement(c.time);
    const double speed = face_.inward * velocity(c.time);
    ParticleStore& particles = c.particles;
    const double* rest = particles.scalar(rest_field_);
    double* x = particles.vector(field::position).c[face_.axis];
    double* u = particles.vector(field::velocity).c[face_.axis];
    double* u_half = particles.vector(field::velocity_half).c[face_.axis];
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (std::isnan(rest[i]))
            continue;
        x[i] = rest[i] + along;
        u[i] = u_half[i] = speed;
    }
}

}  // namespace swell::plugins
