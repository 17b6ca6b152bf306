// The rigid plugin as the registry sees it: its manifest, its types and their
// declared parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "rigid_test_support.hpp"

namespace {

using rigid_test::registry;

TEST(RigidPlugin, ManifestListsBothTypes) {
    const std::vector<std::string> known = registry().known_types("rigid_integrator");
    for (const char* name : {"omelyan_leapfrog", "quaternion_rk4"})
        EXPECT_NE(std::find(known.begin(), known.end(), name), known.end()) << name;
}

TEST(RigidPlugin, TypesDeclareTheirParameters) {
    const swell::TypeInfo& omelyan = registry().type("rigid_integrator", "omelyan_leapfrog");
    const swell::TypeInfo& rk4 = registry().type("rigid_integrator", "quaternion_rk4");
    const auto& types = registry().types().at("rigid_integrator");
    EXPECT_EQ(types.count("omelyan_leapfrog"), 1u);
    EXPECT_EQ(types.count("quaternion_rk4"), 1u);
    const swell::LoadedLibrary* library =
        registry().library_of("rigid_integrator", "quaternion_rk4");
    ASSERT_NE(library, nullptr);
    EXPECT_EQ(library->name, "rigid");
    EXPECT_EQ(library->version, "1.0");
    EXPECT_EQ(omelyan.category, "rigid_integrator");
    EXPECT_FALSE(omelyan.summary.empty());
    EXPECT_FALSE(rk4.summary.empty());

    ASSERT_EQ(omelyan.parameters.size(), 2u);
    const swell::ParameterSpec& tolerance = omelyan.parameters[0];
    EXPECT_EQ(tolerance.name, "tolerance");
    EXPECT_EQ(tolerance.kind, swell::ValueKind::Number);
    EXPECT_EQ(tolerance.presence, swell::Presence::Defaulted);
    EXPECT_EQ(tolerance.default_json.get<double>(), 1e-12);
    ASSERT_TRUE(tolerance.minimum.has_value());
    EXPECT_EQ(*tolerance.minimum, 0.0);
    EXPECT_TRUE(tolerance.minimum_exclusive);
    EXPECT_FALSE(tolerance.text.empty());

    const swell::ParameterSpec& iterations = omelyan.parameters[1];
    EXPECT_EQ(iterations.name, "max_iterations");
    EXPECT_EQ(iterations.kind, swell::ValueKind::Integer);
    EXPECT_EQ(iterations.presence, swell::Presence::Defaulted);
    EXPECT_EQ(iterations.default_json.get<long long>(), 50);
    ASSERT_TRUE(iterations.minimum.has_value());
    EXPECT_EQ(*iterations.minimum, 1.0);
    EXPECT_FALSE(iterations.minimum_exclusive);
    EXPECT_FALSE(iterations.text.empty());

    EXPECT_TRUE(rk4.parameters.empty());
}

// The iteration limit is honoured and reported: one iteration cannot meet a
// tolerance of 1e-12 for a tumbling body (the first change is dt |dw/dt| ~ 1e-3).
TEST(RigidPlugin, IterationLimitIsReported) {
    auto integrator = rigid_test::make_integrator("omelyan_leapfrog", {{"max_iterations", 1}});
    swell::RigidBodyState s = rigid_test::body(
        Eigen::Vector3d(1, 2, 3), Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.4, -0.7, 1.1));
    const swell::RigidStepReport report = integrator->step(s, swell::RigidLoads{}, 1e-3, true);
    EXPECT_EQ(report.iterations, 1);
    EXPECT_FALSE(report.converged);

    auto loose = rigid_test::make_integrator("omelyan_leapfrog", {{"tolerance", 1e-3}});
    const swell::RigidStepReport easy = loose->step(s, swell::RigidLoads{}, 1e-3, false);
    EXPECT_TRUE(easy.converged);
    EXPECT_LE(easy.iterations, 2);

    auto rk4 = rigid_test::make_integrator("quaternion_rk4");
    const swell::RigidStepReport explicit_step = rk4->step(s, swell::RigidLoads{}, 1e-3, false);
    EXPECT_EQ(explicit_step.iterations, 0);
    EXPECT_TRUE(explicit_step.converged);
}

// A body the integrator cannot step is refused with a message, not stepped into NaN.
TEST(RigidPlugin, MasslessBodyIsRefused) {
    for (const char* name : {"omelyan_leapfrog", "quaternion_rk4"}) {
        auto integrator = rigid_test::make_integrator(name);
        swell::RigidBodyState s;  // mass 0
        EXPECT_THROW(integrator->step(s, swell::RigidLoads{}, 1e-3, true), std::invalid_argument)
            << name;
    }
}

}  // namespace
