// The points a scene places, counted before anything is allocated, and the
// memory budget they are held to (scene/point_estimate.hpp,
// machine/memory_budget.hpp).
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "errors.hpp"
#include "geometry/lattice.hpp"
#include "geometry/lattice_range.hpp"
#include "geometry/tank.hpp"
#include "machine/memory_budget.hpp"
#include "scene/point_estimate.hpp"
#include "scene/scene_loader.hpp"
#include "simulation/simulation.hpp"
#include "support/refusal.hpp"
#include "support/scene_files.hpp"

namespace {

using swell_test::refusal_of;

}  // namespace

// Blocks, walls, tanks (their default layers too) and bodies: the estimate is
// the count the simulation makes, and the columns are the store's.
TEST(PointEstimate, CountsWhatTheSimulationPlaces) {
    for (const char* file :
         {"tests/scenes/valid_small_2d.json", "tests/scenes/periodic_body_2d.json",
          "scenes/floating_box/floating_box_2d.json", "scenes/hydrostatic/hydrostatic_3d.json",
          "scenes/dam_break/dam_break_2d.json", "scenes/surfing/surfing_quick.json",
          "scenes/dam_break_obstacle/dam_break_obstacle.json"}) {
        SCOPED_TRACE(file);
        // Without boundary conditions, whose points come at set-up.
        swell::LoadedScene scene = swell_test::load(file, {"/boundaries=[]"});
        const swell::PointEstimate e = swell::estimate_points(scene.resolved, scene.dimension);
        swell::Simulation simulation(scene);
        EXPECT_EQ(e.points, static_cast<double>(simulation.particles().size()));
        EXPECT_EQ(e.columns, simulation.particles().columns().size());
    }
    // With them (inflow, wall_patch, free): the same columns.
    swell::LoadedScene scene = swell_test::load("tests/scenes/channel_body_2d.json");
    swell::Simulation simulation(scene);
    EXPECT_EQ(swell::estimate_points(scene.resolved, scene.dimension).columns,
              simulation.particles().columns().size());
}

TEST(PointEstimate, ASpacingTooSmallIsRefusedWithTheFigures) {
    const std::string why =
        refusal_of("tests/scenes/valid_small_2d.json", {"/fluid/spacing=0.0000001"});
    // Figures far past any machine's memory (4e12 points, petabytes): the
    // test must not allocate them where the budget is larger.
    EXPECT_NE(
        why.find("--set /fluid/spacing: /fluid/spacing: expected a scene whose points fit in "
                 "memory, found about 4.16e+12 points at about 356 bytes a point and about 1.6e+13 "
                 "cells of the neighbour search at 4 bytes a cell, about 1.54 PB"),
        std::string::npos)
        << why;
    EXPECT_NE(why.find("this machine's memory is"), std::string::npos) << why;
    EXPECT_NE(why.find("a run may take 80%"), std::string::npos) << why;
    EXPECT_NE(why.find("the most at /fluid/blocks/0 (about 2.56e+12)"), std::string::npos) << why;
}

TEST(PointEstimate, EveryKindOfPlacedThingIsCounted) {
    // A wall block, a tank's layers and a body, each alone too large.
    for (const auto& [set, pointer] : std::vector<std::pair<std::string, std::string>>{
             {"/walls/0/max=[4000000000,0.04]", "/walls/0"},
             {"/tanks=[{\"min\":[0,0],\"max\":[0.4,0.4],\"layers\":100000000}]", "/tanks/0"},
             {"/bodies=[{\"boxes\":[{\"min\":[0,0.2],\"max\":[0.4,10000000000]}],\"density\":500}]",
              "/bodies/0"}}) {
        const std::string why = refusal_of("tests/scenes/valid_small_2d.json", {set});
        EXPECT_NE(why.find("expected a scene whose points fit in memory"), std::string::npos)
            << why;
        EXPECT_NE(why.find("the most at " + pointer), std::string::npos) << why;
    }
}

TEST(PointEstimate, AStepTooSmallToCountIsRefusedNotOverflowed) {
    const std::string why =
        refusal_of("scenes/hydrostatic/hydrostatic_3d.json", {"/fluid/spacing=1e-300"});
    EXPECT_NE(why.find("found about over 1e308 points"), std::string::npos) << why;
}

TEST(PointEstimate, ABoundaryConditionsPointsAreCheckedAsTheStoreGrows) {
    // A wall patch 40,000 km long, 3 rows: 6e9 points, more than a run can
    // number on any machine; its rows are refused before they are made.
    const std::string why =
        refusal_of("tests/scenes/channel_body_2d.json",
                   {"/boundaries/1/max=[40000000,-0.2]", "/boundaries/1/layers=3"});
    EXPECT_NE(why.find("channel_body_2d.json:16:5: /boundaries/1: boundary 'wall_patch' from "),
              std::string::npos)
        << why;
    EXPECT_NE(why.find("threw during 'set-up': adding 6000000069 points to the 298 there are would "
                       "make about 6e+09 points"),
              std::string::npos)
        << why;
}

TEST(MemoryBudget, TheStoreRefusesWhatCannotFit) {
    swell::ParticleStore store(3);
    store.declare_vector("velocity");
    EXPECT_NO_THROW(store.add_points(100, swell::Kind::Fluid));
    EXPECT_THROW(store.check_room_for(std::size_t{1} << 50), std::length_error);
    EXPECT_THROW(store.add_points(std::size_t{1} << 50, swell::Kind::Fluid), std::length_error);
    EXPECT_EQ(store.size(), 100u);  // nothing was added
}

TEST(MemoryBudget, MorePointsThanAnIndexCanNumberAreRefusedWhateverTheirSize) {
    const auto why = swell::memory_shortfall(5e9, 1e-6);
    ASSERT_TRUE(why);
    EXPECT_NE(why->find("more than the 4294967295 points a run can number"), std::string::npos)
        << *why;
    EXPECT_FALSE(swell::memory_shortfall(1e6, 300));
}

TEST(MemoryBudget, BytesReadAsAPersonReadsThem) {
    EXPECT_EQ(swell::format_bytes(512), "512 bytes");
    EXPECT_EQ(swell::format_bytes(3.1e9), "3.1 GB");
    EXPECT_EQ(swell::format_bytes(2.8e17), "280 PB");
    EXPECT_EQ(swell::format_bytes(5e25), "5e+25 bytes");
}

// The counting the checks rely on agrees with the points fill_box and
// tank_walls make, inside boxes that cut them anywhere.
TEST(LatticeRange, CountsWhatFillBoxAndTankWallsPlace) {
    std::uint32_t state = 12345;
    auto uniform = [&](double lo, double hi) {
        state = state * 1664525u + 1013904223u;
        return lo + (hi - lo) * (state >> 8) / double(1u << 24);
    };
    for (int trial = 0; trial < 200; ++trial) {
        const int dim = 2 + trial % 2;
        const double dx = 0.01 * (1 + trial % 3);
        Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero(),
                        a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
        for (int d = 0; d < dim; ++d) {
            min[d] = uniform(-0.1, 0.1);
            max[d] = min[d] + uniform(0.0, 0.12);
            a[d] = uniform(-0.15, 0.1);
            b[d] = a[d] + uniform(0.0, 0.2);
        }
        auto inside = [&](const std::vector<Eigen::Vector3d>& points) {
            double n = 0;
            for (const auto& p : points) {
                bool in = true;
                for (int d = 0; d < dim; ++d)
                    in = in && p[d] >= a[d] && p[d] <= b[d];
                n += in;
            }
            return n;
        };
        const auto filled = swell::fill_box(min, max, dx, dim);
        const auto ranges = swell::box_lattice(min, max, dx, dim);
        ASSERT_EQ(swell::lattice_points(ranges), static_cast<double>(filled.size()));
        ASSERT_EQ(swell::lattice_points_inside(ranges, a, b, dim), inside(filled));
        const int layers = 1 + trial % 3;
        const bool open_top = trial % 4 < 2;
        const auto walls = swell::tank_walls(min, max, dx, layers, open_top, dim);
        const auto tank = swell::tank_lattice(min, max, dx, layers, open_top, dim);
        ASSERT_EQ(swell::lattice_points(tank.outer) - swell::lattice_points(tank.inner),
                  static_cast<double>(walls.size()));
        ASSERT_EQ(swell::lattice_points_inside(tank.outer, a, b, dim) -
                      swell::lattice_points_inside(tank.inner, a, b, dim),
                  inside(walls));
    }
}

TEST(PointEstimate, TheNeighbourSearchsCellsOverTheDomainAreCounted) {
    // A few points in a corner of a domain ten thousand spacings wide: the
    // cell table, not the points, would take the memory.
    const std::string why = refusal_of(
        "scenes/hydrostatic/hydrostatic_3d.json",
        {"/fluid/spacing=0.00001", "/fluid/blocks/0/max=[0.0001,0.0001,0.0001]", "/tanks=[]"});
    EXPECT_NE(why.find("cells of the neighbour search at 4 bytes a cell"), std::string::npos)
        << why;
    EXPECT_NE(why.find("most of it the cells over the domain"), std::string::npos) << why;
}
