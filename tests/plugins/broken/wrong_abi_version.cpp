// A plugin built for another plugin ABI: the descriptor is filled by hand with
// an ABI version this core does not have.
#include <swell/swell.hpp>

static void register_nothing(swell::Registrar&) {}

extern "C" SWELL_PLUGIN_EXPORT const swell_plugin_descriptor* swell_plugin_entry() {
    static const swell_plugin_descriptor d{sizeof(swell_plugin_descriptor),
                                           999,
                                           SWELL_ABI_FINGERPRINT,
                                           "wrong_abi_version",
                                           "1.0",
                                           &register_nothing};
    return &d;
}
