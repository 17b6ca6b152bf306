// A second library that provides kernel 'cubic_spline', which the shipped
// kernels library provides too: the core must refuse to guess.
#include <swell/swell.hpp>

struct AnotherCubicSpline : swell::Kernel {
    static constexpr const char* type_name = "cubic_spline";
    static constexpr const char* summary = "a clash";
    static std::vector<swell::ParameterSpec> parameters() { return {}; }
    AnotherCubicSpline(const swell::Parameters&, const swell::PluginContext&) {}
    double support() const override { return 2; }
    double value(double) const override { return 0; }
    double derivative(double) const override { return 0; }
};

SWELL_PLUGIN("duplicate_type", "1.0") {
    registrar.add<AnotherCubicSpline>();
}
