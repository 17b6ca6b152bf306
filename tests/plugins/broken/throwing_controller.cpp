// Controllers that throw a std::exception: one mid-run, from update() once
// the simulated time reaches `at`; one from save_state(), when a checkpoint is
// written. The core must stop the run with a message that names the type, the
// library, the phase and the step, and exit 1, never crash.
#include <stdexcept>
#include <string>

#include <swell/swell.hpp>

struct ThrowsMidRun : swell::Controller {
    static constexpr const char* type_name = "throws_mid_run";
    static constexpr const char* summary = "throws from update() from time `at` on";
    static std::vector<swell::ParameterSpec> parameters() {
        return {swell::number("at").default_value(0.0).unit_of("s").describe("when to throw")};
    }
    ThrowsMidRun(const swell::Parameters& p, const swell::PluginContext&) : at_(p.number("at")) {}
    std::vector<swell::PointForce> update(const swell::RigidBodyState&, double time,
                                          double) override {
        if (time >= at_)
            throw std::runtime_error("deliberate failure in update()");
        return {};
    }

  private:
    double at_;
};

struct ThrowsOnSave : swell::Controller {
    static constexpr const char* type_name = "throws_on_save";
    static constexpr const char* summary = "throws from save_state()";
    static std::vector<swell::ParameterSpec> parameters() { return {}; }
    ThrowsOnSave(const swell::Parameters&, const swell::PluginContext&) {}
    std::vector<swell::PointForce> update(const swell::RigidBodyState&, double, double) override {
        return {};
    }
    swell::Json save_state() const override {
        throw std::logic_error("deliberate failure in save_state()");
    }
};

SWELL_PLUGIN("throwing_controller", "1.0") {
    registrar.add<ThrowsMidRun>();
    registrar.add<ThrowsOnSave>();
}
