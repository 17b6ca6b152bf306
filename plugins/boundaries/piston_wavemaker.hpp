// A piston wavemaker (plugin type "piston_wavemaker"): a paddle of wall points
// on part of a face that moves along the face's normal, making waves in a
// tank. Its motion is either regular, a sine whose stroke linear wavemaker
// theory gives for the wave height, period and still-water depth asked for
// (Biesel's transfer function for a piston; docs/method.md, section 6.6), or a
// table of times and displacements (the motion of an experiment's paddle). A
// ramp eases it in over its first periods, so that the start makes no shock.
// The paddle moves between its face, the domain's, and the stroke into the
// domain, X(t) = S/2 (1 - cos omega t): past its mean offset S/2, an
// oscillation of amplitude S/2, the one the theory is for, and it never draws
// water out of the domain behind it.
// The points keep their place on the lattice across the face and move with
// the paddle along the normal; their velocity, the paddle's, enters the SPH
// sums as a wall's prescribed velocity does.
#pragma once

#include <optional>
#include <vector>

#include "domain_face.hpp"

namespace swell::plugins {

// Linear wavemaker theory for a piston in water of depth d (Dean and
// Dalrymple, "Water Wave Mechanics for Engineers and Scientists", 1991,
// section 6.3): the wave number k of the period from the dispersion relation
// omega^2 = g k tanh(k d), and the ratio of the wave's height to the piston's
// full stroke, H / S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd).
struct PistonTheory {
    double wave_number = 0, wave_length = 0, phase_speed = 0, height_over_stroke = 0;
};
PistonTheory piston_theory(double period, double depth, double gravity);

class PistonWavemaker final : public BoundaryCondition {
  public:
    static constexpr const char* type_name = "piston_wavemaker";
    static constexpr const char* summary =
        "a paddle of wall points on a face, moving along its normal: regular waves from linear "
        "wavemaker theory, or a table of displacements";
    static std::vector<ParameterSpec> parameters();
    PistonWavemaker(const Parameters& parameters, const PluginContext& context);

    void setup(ParticleStore& particles, Domain& domain) override;
    void before_forces(StepContext& context) override;

    // The paddle's displacement into the domain and its velocity at time t.
    double displacement(double t) const;
    double velocity(double t) const;
    double stroke() const { return stroke_; }

  private:
    DomainFace face_;
    std::optional<FacePatch> patch_;
    double density_, mass_, spacing_;
    int layers_;
    std::string rest_field_;  // each paddle point's place along the normal at rest; NaN elsewhere
    // Regular waves: X(t) = ramp(t) S/2 (1 - cos omega t).
    double stroke_ = 0, omega_ = 0, ramp_ = 0;
    // Or the table: X by linear interpolation, ramped in the same way.
    std::vector<double> times_, displacements_;
};

}  // namespace swell::plugins
