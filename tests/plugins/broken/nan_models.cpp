// Models that return NaN or an infinity where the core calls them: a kernel
// (seen while the core tabulates it, at set-up), an equation of state (finite
// at rest, NaN once the fluid is compressed by more than 0.1%: seen mid-run,
// after the call that returned it) and a rigid integrator (a NaN position
// after `at`). Each must be reported as that plugin's fault.
#include <limits>

#include <swell/swell.hpp>

namespace {
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
}

struct NanKernel : swell::Kernel {
    static constexpr const char* type_name = "nan_kernel";
    static constexpr const char* summary = "a kernel that is infinite past q = 1";
    static std::vector<swell::ParameterSpec> parameters() { return {}; }
    NanKernel(const swell::Parameters&, const swell::PluginContext&) {}
    double support() const override { return 2; }
    double value(double q) const override {
        return q > 1 ? std::numeric_limits<double>::infinity() : 1 - q / 2;
    }
    double derivative(double) const override { return -0.5; }
};

struct NanAboveRest : swell::EquationOfState {
    static constexpr const char* type_name = "nan_above_rest";
    static constexpr const char* summary = "linear, but NaN above 1.001 rho0";
    static std::vector<swell::ParameterSpec> parameters() { return {}; }
    NanAboveRest(const swell::Parameters&, const swell::PluginContext& c) : rho0_(c.rest_density) {}
    void pressure(const double* density, double* pressure, std::size_t n) const override {
        for (std::size_t i = 0; i < n; ++i)
            pressure[i] = density[i] > 1.001 * rho0_ ? not_a_number : 400 * (density[i] - rho0_);
    }
    double sound_speed() const override { return 20; }

  private:
    double rho0_;
};

struct NanState : swell::RigidIntegrator {
    static constexpr const char* type_name = "nan_state";
    static constexpr const char* summary =
        "leaves the body where it is, then NaN from time 0.002 s";
    static std::vector<swell::ParameterSpec> parameters() { return {}; }
    NanState(const swell::Parameters&, const swell::PluginContext&) {}
    swell::RigidStepReport step(swell::RigidBodyState& state, const swell::RigidLoads&, double dt,
                                bool) override {
        time_ += dt;
        if (time_ > 0.002)
            state.position.x() = not_a_number;
        return {};
    }
    swell::Json save_state() const override { return {{"time", time_}}; }
    void restore_state(const swell::Json& s) override { time_ = s.at("time").get<double>(); }

  private:
    double time_ = 0;
};

SWELL_PLUGIN("nan_models", "1.0") {
    registrar.add<NanKernel>();
    registrar.add<NanAboveRest>();
    registrar.add<NanState>();
}
