// The binary contract between the core and a plugin library.
//
// Every plugin library exports exactly one C symbol, `swell_plugin_entry`, that
// returns a pointer to a static descriptor. The core dlopen()s the library, looks
// the symbol up, and checks, in this order:
//   1. struct_size is at least what this core reads (older descriptors are refused),
//   2. abi_version equals SWELL_PLUGIN_ABI_VERSION,
//   3. fingerprint equals the core's own fingerprint, character for character.
// Only then is register_all called. Write a plugin with the SWELL_PLUGIN macro
// below rather than filling the descriptor by hand.
#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "swell/version.hpp"

namespace swell {
class Registrar;
}

extern "C" {
struct swell_plugin_descriptor {
    std::uint32_t struct_size;    // sizeof(swell_plugin_descriptor) as the plugin saw it
    std::uint32_t abi_version;    // SWELL_PLUGIN_ABI_VERSION as the plugin saw it
    const char* fingerprint;      // SWELL_ABI_FINGERPRINT as the plugin saw it
    const char* library_name;     // a short name, e.g. "tait"
    const char* library_version;  // the plugin's own version, free form
    void (*register_all)(swell::Registrar& registrar);  // registers the library's types
};
}

#define SWELL_STRINGIFY_IMPL(x) #x
#define SWELL_STRINGIFY(x) SWELL_STRINGIFY_IMPL(x)

#if defined(_LIBCPP_VERSION)
#define SWELL_STDLIB_ID "libc++-" SWELL_STRINGIFY(_LIBCPP_ABI_VERSION)
#elif defined(__GLIBCXX__)
#define SWELL_STDLIB_ID "libstdc++-cxx11abi" SWELL_STRINGIFY(_GLIBCXX_USE_CXX11_ABI)
#else
#define SWELL_STDLIB_ID "unknown-stdlib"
#endif

// Everything that must match between the core and a plugin for C++ objects to
// cross the library boundary safely: the SDK version (major.minor), the C++
// standard library and its ABI, the scalar type, and the versions of the
// header-only libraries whose types appear in the interfaces.
#define SWELL_ABI_FINGERPRINT \
    "sdk=" SWELL_STRINGIFY(SWELL_SDK_VERSION_MAJOR) "." SWELL_STRINGIFY(               \
        SWELL_SDK_VERSION_MINOR) ";stdlib=" SWELL_STDLIB_ID                            \
                                 ";scalar=double"                                      \
                                 ";nlohmann_json=" SWELL_STRINGIFY(                    \
                                     NLOHMANN_JSON_VERSION_MAJOR) "." SWELL_STRINGIFY( \
                                     NLOHMANN_JSON_VERSION_MINOR) ";eigen=" SWELL_STRINGIFY(EIGEN_WORLD_VERSION) "." SWELL_STRINGIFY(EIGEN_MAJOR_VERSION)

#define SWELL_PLUGIN_EXPORT __attribute__((visibility("default")))

// Defines the library's entry point. The block that follows is the body of the
// library's register function and sees a `swell::Registrar& registrar`:
//
//   SWELL_PLUGIN("my_kernels", "1.0") {
//       registrar.add<MyKernel>();
//   }
#define SWELL_PLUGIN(LIBRARY_NAME, LIBRARY_VERSION)                                      \
    static void swell_register_all_(::swell::Registrar& registrar);                      \
    extern "C" SWELL_PLUGIN_EXPORT const swell_plugin_descriptor* swell_plugin_entry() { \
        static const swell_plugin_descriptor descriptor{sizeof(swell_plugin_descriptor), \
                                                        SWELL_PLUGIN_ABI_VERSION,        \
                                                        SWELL_ABI_FINGERPRINT,           \
                                                        LIBRARY_NAME,                    \
                                                        LIBRARY_VERSION,                 \
                                                        &swell_register_all_};           \
        return &descriptor;                                                              \
    }                                                                                    \
    static void swell_register_all_([[maybe_unused]] ::swell::Registrar& registrar)
