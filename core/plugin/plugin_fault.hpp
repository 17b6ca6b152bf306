// A plugin's faults reported as the core's own errors: every call the core
// makes into a plugin object goes through call_plugin(), so that an exception
// of any type (std::exception or not) leaves the core as an InputError (before
// the first step) or a RunError (during the run) that names the plugin type,
// the library it came from, the scene's place and the phase, never as a crash.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>

#include "errors.hpp"

namespace swell {

// Who a plugin object is: what the scene asked for and where it came from.
struct PluginOrigin {
    std::string category;           // "controller", as registered
    std::string type;               // "ode_inclination", as in the scene
    std::string pointer;            // "/bodies/0/controller", its place in the scene
    std::filesystem::path library;  // the shared library that registered the type

    // "controller 'ode_inclination' (/bodies/0/controller) from /path/controllers.so";
    // the place is left out when `with_pointer` is false (a message that
    // starts with the scene's place already has it).
    std::string describe(bool with_pointer = true) const;
};

struct SceneSource;

// Where the core was when it called the plugin.
struct CallSite {
    const char* phase = "";  // "controllers", "tabulating the kernel", ...
    std::int64_t step = -1;  // steps completed; < 0: set-up, before the first step
    double time = 0;         // simulated time [s]
    // At set-up, the scene the plugin was named in: the error then starts
    // with the file, line and column of the plugin's place, like any other
    // error in the scene. Null: the message names the place itself.
    const SceneSource* scene = nullptr;

    bool during_run() const { return step >= 0; }
    static CallSite setup(const char* phase, const SceneSource* scene = nullptr) {
        return {phase, -1, 0.0, scene};
    }
    static CallSite run(const char* phase, std::int64_t step, double time) {
        return {phase, step, time, nullptr};
    }
};

// What the exception being handled says: its what(), or that it is not a
// std::exception. Call only inside a catch block.
std::string current_exception_text();

// "ORIGIN VERB during 'PHASE' at step N, t = T s: DETAIL" (no step at set-up).
std::string plugin_fault_message(const PluginOrigin& who, const CallSite& site,
                                 std::string_view verb, std::string_view detail,
                                 bool with_pointer = true);

// Throws the error for a plugin fault at `site`: InputError at set-up (through
// the scene's fail() when the site has the scene), RunError during the run.
[[noreturn]] void throw_plugin_fault(const PluginOrigin& who, const CallSite& site,
                                     std::string_view verb, std::string_view detail);

// Runs `call` (which calls the plugin) and returns what it returns; an
// exception of any type leaving it becomes the error for `site`, saying what
// the plugin threw. The message is built only on failure, and a try block
// costs nothing on the path that does not throw.
template <class Call>
decltype(auto) call_plugin(const PluginOrigin& who, const CallSite& site, Call&& call) {
    try {
        return std::forward<Call>(call)();
    } catch (...) {
        throw_plugin_fault(who, site, "threw", current_exception_text());
    }
}

}  // namespace swell
