// A library that registers the same type twice.
#include "test_eos.hpp"

struct Twice : TestEquationOfState {
    static constexpr const char* type_name = "twice";
    static constexpr const char* summary = "registered twice";
    Twice(const swell::Parameters&, const swell::PluginContext&) {}
};

SWELL_PLUGIN("registers_twice", "1.0") {
    registrar.add<Twice>();
    registrar.add<Twice>();
}
