// A library whose manifest promises eos 'promised' but which registers eos 'other'.
#include "test_eos.hpp"

struct Other : TestEquationOfState {
    static constexpr const char* type_name = "other";
    static constexpr const char* summary = "not what the manifest says";
    Other(const swell::Parameters&, const swell::PluginContext&) {}
};

SWELL_PLUGIN("manifest_mismatch", "1.0") {
    registrar.add<Other>();
}
