// The boundary plugins of the surfing scene: the inflow layer, the free
// boundary and walls on part of a face, each against counts that follow from
// the geometry alone.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "errors.hpp"
#include "fluid/fluid_fields.hpp"
#include "plugin/plugin_registry.hpp"
#include "scene/scene_loader.hpp"
#include "scene/scene_validator.hpp"
#include "simulation/simulation.hpp"
#include "support/scene_files.hpp"

namespace {

using swell_test::load;

// Rows k = 0, 1, ... of a layer start at depth (k + 1/2) dx behind a face and
// move at v; after `drifts` steps of dt, how many are past `distance` beyond the face.
long long rows_past(double distance, double v, double dt, long long drifts, double dx) {
    long long rows = 0;
    while ((static_cast<double>(rows) + 0.5) * dx + distance < v * dt * static_cast<double>(drifts))
        ++rows;
    return rows;
}

}  // namespace

// A jet without gravity or walls: every point keeps its lattice place and
// velocity, so the inflow's, the free boundary's and the removal's counts are
// known exactly at every step: rows of 5 points enter when they cross x = 0,
// become ghosts past x = 0.4 and are removed past 0.4 + h.
TEST(Inflow, FeedsRowsAtTheInflowVelocityAndTheFreeFaceLetsThemGo) {
    auto scene = load("tests/scenes/inflow_jet_2d.json");
    swell::Simulation s(scene);
    const double dx = 0.02, v = 1.0, dt = s.time_step(), h = 0.02;
    const long long per_row = 5;
    ASSERT_EQ(s.particles().count(swell::Kind::Ghost), 3u * per_row);  // layers cover 2h + dx
    while (!s.finished()) {
        s.step();
        // The boundaries ran before this step's drift: they saw steps - 1 drifts.
        const long long drifts = s.steps() - 1;
        const swell::PointLedger& l = s.point_ledger();
        ASSERT_EQ(l.to_fluid, per_row * rows_past(0.0, v, dt, drifts, dx)) << "step " << s.steps();
        ASSERT_EQ(l.to_ghost, per_row * rows_past(0.4, v, dt, drifts, dx)) << "step " << s.steps();
        ASSERT_EQ(l.removed, per_row * rows_past(0.4 + h, v, dt, drifts, dx))
            << "step " << s.steps();
        ASSERT_EQ(static_cast<long long>(s.particles().count(swell::Kind::Fluid)),
                  l.to_fluid - l.to_ghost);
        // The layer is refilled: never thinner than 2 rows, never thicker than 3.
        const long long layer = static_cast<long long>(s.particles().count(swell::Kind::Ghost)) -
                                (l.to_ghost - l.removed);
        ASSERT_GE(layer, 2 * per_row);
        ASSERT_LE(layer, 3 * per_row);
    }
    // Undisturbed: uniform density, pressure zero, every point at the inflow velocity.
    EXPECT_EQ(s.max_density_deviation(), 0.0);
    const double mass = 1000 * dx * dx;
    EXPECT_NEAR(s.kinetic_energy(),
                0.5 * mass * v * v * static_cast<double>(s.particles().count(swell::Kind::Fluid)),
                1e-12);
}

// The free boundary on its own, on hand-placed points: out -> ghost (velocity
// frozen, rho0), back in -> fluid, beyond h -> removed; periodic axes never
// count as outside.
class FreeBoundaryPoints : public ::testing::Test {
  protected:
    void SetUp() override {
        swell::SceneSource source;
        source.file = "boundary_test";
        swell::SceneValidator validator(source, registry, 2);
        const swell::Json resolved = validator.value(
            swell::Json{{"type", "free"}}, swell::plugin("b", "boundary"), "/boundaries/0");
        swell::PluginContext context;
        context.dimension = 2;
        context.spacing = 0.02;
        context.smoothing_length = 0.02;
        context.rest_density = 1000;
        context.pointer = "/boundaries/0";
        free = registry.create<swell::BoundaryCondition>(
            "free", swell::Parameters(resolved, "/boundaries/0"), context);
        for (const char* f : {swell::field::velocity, swell::field::velocity_half})
            particles.declare_vector(f);
        particles.declare_scalar(swell::field::density, 1000);
        particles.declare_scalar(swell::field::mass, 0.4);
        domain.dimension = 2;
        domain.min = Eigen::Vector3d(0, 0, 0);
        domain.max = Eigen::Vector3d(1, 1, 0);
        free->setup(particles, domain);
    }
    swell::PointLedger call() {
        swell::StepContext c{particles, domain, 0, 1e-3, 0, 0.02, 0.02, 1000, {}};
        free->before_forces(c);
        return c.ledger;
    }
    swell::PluginRegistry registry{{SWELL_TEST_PLUGIN_DIR}};
    std::unique_ptr<swell::BoundaryCondition> free;
    swell::ParticleStore particles{2};
    swell::Domain domain;
};

TEST_F(FreeBoundaryPoints, ConvertsReturnsAndRemoves) {
    particles.add_points(3, swell::Kind::Fluid);
    particles.set_vector_at(swell::field::position, 0, {0.5, 0.5, 0});    // inside
    particles.set_vector_at(swell::field::position, 1, {1.005, 0.5, 0});  // just out
    particles.set_vector_at(swell::field::position, 2, {-0.03, 0.5, 0});  // beyond h at once
    particles.set_vector_at(swell::field::velocity, 1, {1.0, 0.25, 0});
    particles.scalar(swell::field::density)[1] = 1010;
    swell::PointLedger l = call();
    EXPECT_EQ(l.to_ghost, 2);
    EXPECT_EQ(l.removed, 0);  // a point becomes a ghost first, and is removed on a later call
    EXPECT_EQ(particles.kind()[1], swell::Kind::Ghost);
    EXPECT_EQ(particles.scalar(swell::field::density)[1], 1000.0);
    EXPECT_EQ(particles.vector_at(swell::field::velocity_half, 1), Eigen::Vector3d(1.0, 0.25, 0));

    l = call();  // the ghost beyond h goes; the one within h stays
    EXPECT_EQ(l.removed, 1);
    ASSERT_EQ(particles.size(), 2u);
    EXPECT_EQ(particles.kind()[1], swell::Kind::Ghost);

    particles.set_vector_at(swell::field::position, 1, {0.999, 0.5, 0});  // back inside
    l = call();
    EXPECT_EQ(l.to_fluid, 1);
    EXPECT_EQ(particles.kind()[1], swell::Kind::Fluid);

    domain.periodic[0] = true;  // x wraps: never outside along x
    particles.set_vector_at(swell::field::position, 1, {1.5, 0.5, 0});
    l = call();
    EXPECT_EQ(l.to_ghost, 0);
    EXPECT_EQ(particles.kind()[1], swell::Kind::Fluid);
}

// Ghosts the free boundary does not own (an inflow layer's) are left alone.
TEST_F(FreeBoundaryPoints, LeavesOtherGhostsAlone) {
    particles.add_points(1, swell::Kind::Ghost);
    particles.set_vector_at(swell::field::position, 0, {-0.5, 0.5, 0});
    particles.scalar("ghost_source")[0] = 7;
    const swell::PointLedger l = call();
    EXPECT_EQ(l.removed, 0);
    EXPECT_EQ(particles.size(), 1u);
}

// The bottom of the channel scene: 2 layers (2h / dx) of 38 points under
// -0.46 <= x < 0.3, at depths dx/2 and 3dx/2 below the face, carrying the
// prescribed velocity.
TEST(WallPatch, LaysRowsBehindPartOfAFace) {
    auto scene = load("tests/scenes/channel_body_2d.json");
    swell::Simulation s(scene);
    const auto& p = s.particles();
    std::size_t walls = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind()[i] != swell::Kind::Wall)
            continue;
        ++walls;
        const Eigen::Vector3d x = p.vector_at(swell::field::position, i);
        EXPECT_GT(x[0], -0.46);
        EXPECT_LT(x[0], 0.3);
        const double depth = -0.2 - x[1];
        EXPECT_TRUE(std::abs(depth - 0.01) < 1e-12 || std::abs(depth - 0.03) < 1e-12) << depth;
        EXPECT_EQ(p.vector_at(swell::field::velocity, i), Eigen::Vector3d(2, 0, 0));
    }
    EXPECT_EQ(walls, 76u);
}

// Scene mistakes are named at their place.
TEST(Inflow, RefusesAVelocityOutOfTheDomainAndARectangleOffTheFace) {
    try {
        auto scene = load("tests/scenes/inflow_jet_2d.json", {"/boundaries/0/velocity=[-1, 0]"});
        swell::Simulation s(scene);
        FAIL() << "accepted";
    } catch (const swell::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/boundaries/0"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("must point into the domain"), std::string::npos)
            << e.what();
    }
    try {
        auto scene = load("tests/scenes/inflow_jet_2d.json", {"/boundaries/0/min=[0.1, 0.04]"});
        swell::Simulation s(scene);
        FAIL() << "accepted";
    } catch (const swell::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("on the face x = 0"), std::string::npos) << e.what();
    }
}
