// call_plugin: whatever a plugin throws leaves the core as one of its own
// errors, InputError before the first step and RunError during the run, with
// the plugin's type, library, place and the phase in the message.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "errors.hpp"
#include "plugin/finite_outputs.hpp"
#include "plugin/plugin_fault.hpp"

namespace {

const swell::PluginOrigin who{"controller", "surfer", "/bodies/0/controller",
                              "/plugins/my_controllers.so"};

template <class Error, class Call>
std::string message_of(const swell::CallSite& site, Call call) {
    try {
        swell::call_plugin(who, site, call);
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "no error of the expected type";
    return "";
}

}  // namespace

TEST(PluginFault, AStandardExceptionDuringTheRunIsARunErrorNamingEverything) {
    const std::string m = message_of<swell::RunError>(
        swell::CallSite::run("controllers", 120, 0.06), [] { throw std::runtime_error("boom"); });
    EXPECT_EQ(m,
              "controller 'surfer' (/bodies/0/controller) from /plugins/my_controllers.so threw "
              "during 'controllers' at step 120, t = 0.06 s: boom");
}

TEST(PluginFault, AnExceptionNotDerivedFromStdExceptionIsCaughtToo) {
    const std::string m =
        message_of<swell::RunError>(swell::CallSite::run("controllers", 3, 0.5), [] { throw 42; });
    EXPECT_NE(m.find("threw during 'controllers' at step 3, t = 0.5 s: an exception not derived "
                     "from std::exception"),
              std::string::npos)
        << m;
}

TEST(PluginFault, AtSetUpItIsAnInputErrorWithoutAStep) {
    const std::string m = message_of<swell::InputError>(
        swell::CallSite::setup("set-up"), [] { throw std::invalid_argument("no such face"); });
    EXPECT_EQ(m,
              "controller 'surfer' (/bodies/0/controller) from /plugins/my_controllers.so threw "
              "during 'set-up': no such face");
}

TEST(PluginFault, WhatThePluginReturnsPassesThrough) {
    int calls = 0;
    const double v = swell::call_plugin(who, swell::CallSite::run("x", 0, 0), [&] {
        ++calls;
        return 2.5;
    });
    EXPECT_EQ(v, 2.5);
    EXPECT_EQ(calls, 1);
}

TEST(FiniteOutputs, FindsTheFirstNanOrInfinityAndNothingInFiniteData) {
    double values[1000];
    for (int i = 0; i < 1000; ++i)
        values[i] = 1e300 * (i % 3 - 1);
    EXPECT_EQ(swell::first_non_finite(values, 1000), 1000u);
    values[777] = std::numeric_limits<double>::infinity();
    values[900] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(swell::first_non_finite(values, 1000), 777u);
    values[777] = -std::numeric_limits<double>::infinity();
    EXPECT_EQ(swell::first_non_finite(values, 1000), 777u);
    EXPECT_EQ(swell::first_non_finite(values, 0), 0u);
}

TEST(FiniteOutputs, NamesTheMembersOfABodyStateThatAreNotFinite) {
    swell::RigidBodyState s;
    EXPECT_EQ(swell::non_finite_members(s), "");
    s.velocity_half.y() = std::numeric_limits<double>::quiet_NaN();
    s.orientation(2, 1) = std::numeric_limits<double>::infinity();
    EXPECT_EQ(swell::non_finite_members(s), "velocity_half, orientation");
    EXPECT_EQ(swell::format_vector(s.velocity_half), "(0, nan, 0)");
}
