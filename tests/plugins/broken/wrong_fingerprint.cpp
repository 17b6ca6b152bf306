// A plugin whose fingerprint says it was built with single precision: same
// ABI version, but the C++ types would not match.
#include <swell/swell.hpp>

static void register_nothing(swell::Registrar&) {}

extern "C" SWELL_PLUGIN_EXPORT const swell_plugin_descriptor* swell_plugin_entry() {
    static const swell_plugin_descriptor d{sizeof(swell_plugin_descriptor),
                                           SWELL_PLUGIN_ABI_VERSION,
                                           "sdk=0.1;stdlib=libstdc++-cxx11abi1;scalar=float",
                                           "wrong_fingerprint",
                                           "1.0",
                                           &register_nothing};
    return &d;
}
