// A type whose constructor throws: the core must report it, with the type,
// the library and the scene's place, and not crash.
#include <stdexcept>

#include "test_eos.hpp"

struct ThrowingEquationOfState : TestEquationOfState {
    static constexpr const char* type_name = "throwing";
    static constexpr const char* summary = "always refuses";
    ThrowingEquationOfState(const swell::Parameters&, const swell::PluginContext&) {
        throw std::runtime_error("deliberate failure in the constructor");
    }
};

SWELL_PLUGIN("throwing_factory", "1.0") {
    registrar.add<ThrowingEquationOfState>();
}
