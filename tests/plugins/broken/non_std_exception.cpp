// A boundary condition that throws something that is not a std::exception
// (an int) after its third step's integration: a `catch (const
// std::exception&)` would let it through to std::terminate. The core must
// report it like any other fault of the plugin.
#include <swell/swell.hpp>

struct ThrowsNonStd : swell::BoundaryCondition {
    static constexpr const char* type_name = "throws_non_std";
    static constexpr const char* summary = "throws an int from after_integration() at step 3";
    static std::vector<swell::ParameterSpec> parameters() { return {}; }
    ThrowsNonStd(const swell::Parameters&, const swell::PluginContext&) {}
    void after_integration(swell::StepContext& context) override {
        if (context.step == 3)
            throw 42;
    }
};

SWELL_PLUGIN("non_std_exception", "1.0") {
    registrar.add<ThrowsNonStd>();
}
