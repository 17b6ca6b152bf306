// An equation of state written outside swell: the Tait equation plus a
// constant background pressure (which keeps the pressure positive and so
// tames the tensile instability). Built against the installed SDK only.
#include <cmath>

#include <swell/swell.hpp>

class BackgroundPressureTait final : public swell::EquationOfState {
  public:
    static constexpr const char* type_name = "tait_background";
    static constexpr const char* summary = "Tait equation plus a constant background pressure";

    static std::vector<swell::ParameterSpec> parameters() {
        return {
            swell::number("c").greater_than(0).unit_of("m/s").describe("numerical speed of sound"),
            swell::number("gamma").default_value(7.0).at_least(1).describe("Tait exponent"),
            swell::number("background")
                .default_value(0.0)
                .at_least(0)
                .unit_of("Pa")
                .describe("pressure added everywhere"),
        };
    }

    BackgroundPressureTait(const swell::Parameters& p, const swell::PluginContext& context)
        : c_(p.number("c")),
          gamma_(p.number("gamma")),
          background_(p.number("background")),
          rho0_(context.rest_density) {}

    void pressure(const double* density, double* pressure, std::size_t n) const override {
        const double b = c_ * c_ * rho0_ / gamma_;
        for (std::size_t i = 0; i < n; ++i)
            pressure[i] = b * (std::pow(density[i] / rho0_, gamma_) - 1.0) + background_;
    }
    double sound_speed() const override { return c_; }

  private:
    double c_, gamma_, background_, rho0_;
};

SWELL_PLUGIN("my_eos", "1.0") {
    registrar.add<BackgroundPressureTait>();
}
