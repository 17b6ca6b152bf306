#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "swell/particle_store.hpp"

using swell::Kind;
using swell::ParticleStore;

TEST(ParticleStore, TwoDimensionalStoreHasNoThirdComponent) {
    ParticleStore store(2);
    store.declare_vector("velocity");
    EXPECT_EQ(store.columns().count("velocity.2"), 0u);
    EXPECT_EQ(store.columns().count("velocity.1"), 1u);
    EXPECT_EQ(store.vector("velocity").c[2], nullptr);
    // The always-present position field follows the same rule.
    EXPECT_EQ(store.columns().count("position.2"), 0u);
    EXPECT_EQ(store.vector("position").c[2], nullptr);
    // vector_at fills the missing component with 0 and set_vector_at ignores it.
    store.add_points(1, Kind::Fluid);
    store.set_vector_at("velocity", 0, Eigen::Vector3d(1.0, 2.0, 3.0));
    EXPECT_EQ(store.vector_at("velocity", 0), Eigen::Vector3d(1.0, 2.0, 0.0));
}

TEST(ParticleStore, ThreeDimensionalStoreHasThreeColumnsPerVector) {
    ParticleStore store(3);
    store.declare_vector("velocity");
    for (int d = 0; d < 3; ++d)
        EXPECT_EQ(store.columns().count("velocity." + std::to_string(d)), 1u) << "axis " << d;
    EXPECT_EQ(store.columns().count("velocity.3"), 0u);
    store.add_points(2, Kind::Fluid);  // (the columns of an empty store may have no storage)
    store.set_vector_at("velocity", 1, Eigen::Vector3d(1.0, 2.0, 3.0));
    ASSERT_NE(store.vector("velocity").c[2], nullptr);
    EXPECT_EQ(store.vector("velocity").c[2][1], 3.0);
    EXPECT_EQ(store.vector_at("velocity", 1), Eigen::Vector3d(1.0, 2.0, 3.0));
}

TEST(ParticleStore, OnlyTwoAndThreeDimensionsAreAccepted) {
    EXPECT_THROW(ParticleStore(1), std::invalid_argument);
    EXPECT_THROW(ParticleStore(4), std::invalid_argument);
}

TEST(ParticleStore, NewStoreHasOnlyPosition) {
    ParticleStore store(3);
    EXPECT_EQ(store.size(), 0u);
    EXPECT_EQ(store.next_id(), 0u);
    EXPECT_EQ(store.field_names(), std::vector<std::string>{"position"});
    EXPECT_TRUE(store.has("position"));
    EXPECT_TRUE(store.is_vector("position"));
    EXPECT_FALSE(store.has("density"));
}

TEST(ParticleStore, DeclaredFieldsAreListedWithTheirShape) {
    ParticleStore store(3);
    store.declare_scalar("density", 1000.0);
    store.declare_vector("velocity");
    EXPECT_TRUE(store.has("density"));
    EXPECT_FALSE(store.is_vector("density"));
    EXPECT_TRUE(store.has("velocity"));
    EXPECT_TRUE(store.is_vector("velocity"));
    EXPECT_FALSE(store.is_vector("undeclared"));
    std::vector<std::string> names = store.field_names();
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"density", "position", "velocity"}));
}

TEST(ParticleStore, AddPointsGivesInitialValuesAndSequentialIds) {
    ParticleStore store(3);
    store.declare_scalar("density", 1000.0);
    store.declare_vector("velocity", -2.5);

    EXPECT_EQ(store.add_points(4, Kind::Fluid), 0u);
    EXPECT_EQ(store.add_points(3, Kind::Wall), 4u);  // returns the index of the first new point
    ASSERT_EQ(store.size(), 7u);
    EXPECT_EQ(store.next_id(), 7u);

    const double* rho = store.scalar("density");
    const swell::ConstVectorColumns u = std::as_const(store).vector("velocity");
    const swell::ConstVectorColumns x = std::as_const(store).vector("position");
    for (std::size_t i = 0; i < store.size(); ++i) {
        EXPECT_EQ(store.id()[i], i);  // sequential from 0
        EXPECT_EQ(store.kind()[i], i < 4 ? Kind::Fluid : Kind::Wall);
        EXPECT_EQ(rho[i], 1000.0);
        for (int d = 0; d < 3; ++d) {
            EXPECT_EQ(u[d][i], -2.5);
            EXPECT_EQ(x[d][i], 0.0);  // position is declared with initial 0
        }
    }
}

TEST(ParticleStore, FieldDeclaredLaterFillsExistingPointsWithItsInitialValue) {
    ParticleStore store(2);
    store.add_points(5, Kind::Fluid);
    store.declare_scalar("pressure", 7.0);
    const double* p = store.scalar("pressure");
    for (std::size_t i = 0; i < 5; ++i)
        EXPECT_EQ(p[i], 7.0);
}

TEST(ParticleStore, RedeclaringWithTheSameShapeKeepsValuesAndInitial) {
    ParticleStore store(3);
    store.declare_scalar("density", 1000.0);
    store.add_points(2, Kind::Fluid);
    store.scalar("density")[1] = 1234.0;
    store.declare_scalar("density", 5.0);  // no-op: the field exists as a scalar
    EXPECT_EQ(store.scalar("density")[0], 1000.0);
    EXPECT_EQ(store.scalar("density")[1], 1234.0);
    store.add_points(1, Kind::Fluid);
    EXPECT_EQ(store.scalar("density")[2], 1000.0);  // the first initial value still applies
}

TEST(ParticleStore, DeclaringAScalarWithTheNameOfAVectorThrows) {
    ParticleStore store(3);
    store.declare_vector("velocity");
    EXPECT_THROW(store.declare_scalar("velocity"), std::logic_error);
    EXPECT_THROW(store.declare_scalar("position"), std::logic_error);
    // The failed declaration left the vector field as it was.
    EXPECT_TRUE(store.is_vector("velocity"));
    EXPECT_EQ(store.columns().count("velocity"), 0u);
}

TEST(ParticleStore, DeclaringAVectorWithTheNameOfAScalarThrows) {
    ParticleStore store(3);
    store.declare_scalar("density");
    EXPECT_THROW(store.declare_vector("density"), std::logic_error);
    EXPECT_FALSE(store.is_vector("density"));
    EXPECT_EQ(store.columns().count("density.0"), 0u);
}

TEST(ParticleStore, UnknownFieldThrowsOutOfRangeListingDeclaredFields) {
    ParticleStore store(3);
    store.declare_scalar("density");
    store.declare_vector("velocity");
    try {
        store.scalar("pressure");
        FAIL() << "scalar(\"pressure\") did not throw";
    } catch (const std::out_of_range& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("pressure"), std::string::npos) << message;
        for (const char* field : {"density", "position", "velocity"})
            EXPECT_NE(message.find(field), std::string::npos)
                << field << " missing in: " << message;
    }
    EXPECT_THROW(std::as_const(store).scalar("pressure"), std::out_of_range);
    EXPECT_THROW(store.vector("acceleration"), std::out_of_range);
    EXPECT_THROW(std::as_const(store).vector("acceleration"), std::out_of_range);
    EXPECT_THROW(store.vector_at("acceleration", 0), std::out_of_range);
}

TEST(ParticleStore, AccessingAFieldWithTheWrongShapeThrowsOutOfRange) {
    ParticleStore store(3);
    store.declare_scalar("density");
    store.declare_vector("velocity");
    EXPECT_THROW(store.scalar("velocity"), std::out_of_range);
    EXPECT_THROW(store.vector("density"), std::out_of_range);
}

TEST(ParticleStore, RemoveIfKeepsOrderOfTheRemainingPoints) {
    ParticleStore store(3);
    store.declare_scalar("tag");
    store.add_points(10, Kind::Fluid);
    double* tag = store.scalar("tag");
    for (std::size_t i = 0; i < 10; ++i) {
        tag[i] = 100.0 + static_cast<double>(i);
        store.vector("position")[1][i] = -static_cast<double>(i);
        if (i % 3 == 0)
            store.kind()[i] = Kind::Wall;
    }

    // Remove the points with indices 0, 2, 3, 7.
    const std::set<std::size_t> doomed{0, 2, 3, 7};
    EXPECT_EQ(store.remove_if([&](std::size_t i) { return doomed.count(i) != 0; }), 4u);

    const std::vector<std::uint64_t> expected{1, 4, 5, 6, 8, 9};
    ASSERT_EQ(store.size(), expected.size());
    tag = store.scalar("tag");
    for (std::size_t k = 0; k < expected.size(); ++k) {
        const std::uint64_t old = expected[k];
        EXPECT_EQ(store.id()[k], old);
        EXPECT_EQ(tag[k], 100.0 + static_cast<double>(old));
        EXPECT_EQ(store.vector("position")[1][k], -static_cast<double>(old));
        EXPECT_EQ(store.kind()[k], old % 3 == 0 ? Kind::Wall : Kind::Fluid);
    }
}

// remove_if moves the kept points in runs: random removals (runs of every
// length, at both ends) against the points kept one by one.
TEST(ParticleStore, RemoveIfMatchesKeepingPointsOneByOne) {
    std::mt19937 random(2024);
    for (int trial = 0; trial < 50; ++trial) {
        ParticleStore store(2);
        store.declare_scalar("tag");
        const std::size_t n = 1 + random() % 300;
        store.add_points(n, Kind::Fluid);
        for (std::size_t i = 0; i < n; ++i)
            store.scalar("tag")[i] = static_cast<double>(i) + 0.5;
        const double share = (trial % 5) / 4.0;  // none, a quarter, ..., all removed
        std::vector<char> drop(n);
        std::vector<double> kept_tags;
        std::vector<std::uint64_t> kept_ids;
        for (std::size_t i = 0; i < n; ++i) {
            drop[i] = std::uniform_real_distribution<double>(0, 1)(random) < share;
            if (!drop[i]) {
                kept_tags.push_back(static_cast<double>(i) + 0.5);
                kept_ids.push_back(store.id()[i]);
            }
        }
        EXPECT_EQ(store.remove_if([&](std::size_t i) { return drop[i] != 0; }),
                  n - kept_tags.size());
        ASSERT_EQ(store.size(), kept_tags.size());
        EXPECT_EQ(std::vector<double>(store.scalar("tag"), store.scalar("tag") + store.size()),
                  kept_tags);
        EXPECT_EQ(std::vector<std::uint64_t>(store.id(), store.id() + store.size()), kept_ids);
    }
}

TEST(ParticleStore, RemoveIfWithNothingToRemoveChangesNothing) {
    ParticleStore store(2);
    store.add_points(3, Kind::Fluid);
    EXPECT_EQ(store.remove_if([](std::size_t) { return false; }), 0u);
    EXPECT_EQ(store.size(), 3u);
    EXPECT_EQ(store.remove_if([](std::size_t) { return true; }), 3u);
    EXPECT_EQ(store.size(), 0u);
    EXPECT_EQ(store.next_id(), 3u);
}

TEST(ParticleStore, IdsAreNeverReusedAfterRemoval) {
    ParticleStore store(3);
    store.add_points(5, Kind::Fluid);                       // ids 0..4
    store.remove_if([](std::size_t i) { return i >= 3; });  // drops ids 3 and 4
    EXPECT_EQ(store.next_id(), 5u);
    EXPECT_EQ(store.add_points(2, Kind::Ghost), 3u);  // appended after the survivors
    ASSERT_EQ(store.size(), 5u);
    const std::vector<std::uint64_t> ids(store.id(), store.id() + store.size());
    EXPECT_EQ(ids, (std::vector<std::uint64_t>{0, 1, 2, 5, 6}));  // 3 and 4 are gone for good
    EXPECT_EQ(store.next_id(), 7u);
    EXPECT_EQ(std::set<std::uint64_t>(ids.begin(), ids.end()).size(), ids.size());
}

TEST(ParticleStore, PermuteReordersEveryColumnConsistently) {
    ParticleStore store(3);
    store.declare_scalar("density");
    store.declare_vector("velocity");
    store.add_points(3, Kind::Fluid);
    store.add_points(2, Kind::Rigid);
    for (std::size_t i = 0; i < store.size(); ++i) {
        const double v = static_cast<double>(i);
        store.scalar("density")[i] = 1000.0 + v;
        store.set_vector_at("position", i, Eigen::Vector3d(v, 10.0 + v, 20.0 + v));
        store.set_vector_at("velocity", i, Eigen::Vector3d(-v, -10.0 - v, -20.0 - v));
    }

    const std::vector<std::uint32_t> order{3, 0, 4, 2, 1};  // new k is old order[k]
    store.permute(order);

    ASSERT_EQ(store.size(), order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        const double v = static_cast<double>(order[k]);
        EXPECT_EQ(store.id()[k], order[k]);
        EXPECT_EQ(store.kind()[k], order[k] >= 3 ? Kind::Rigid : Kind::Fluid);
        EXPECT_EQ(store.scalar("density")[k], 1000.0 + v);
        EXPECT_EQ(store.vector_at("position", k), Eigen::Vector3d(v, 10.0 + v, 20.0 + v));
        EXPECT_EQ(store.vector_at("velocity", k), Eigen::Vector3d(-v, -10.0 - v, -20.0 - v));
    }
    // Permuting does not create ids.
    EXPECT_EQ(store.next_id(), 5u);
}

TEST(ParticleStore, PermuteRefusesAnOrderOfTheWrongLength) {
    ParticleStore store(2);
    store.add_points(3, Kind::Fluid);
    EXPECT_THROW(store.permute({0, 1}), std::invalid_argument);
    EXPECT_THROW(store.permute({0, 1, 2, 0}), std::invalid_argument);
}

TEST(ParticleStore, CountsPointsOfEachKind) {
    ParticleStore store(3);
    store.add_points(4, Kind::Fluid);
    store.add_points(2, Kind::Wall);
    store.add_points(1, Kind::Ghost);
    EXPECT_EQ(store.count(Kind::Fluid), 4u);
    EXPECT_EQ(store.count(Kind::Wall), 2u);
    EXPECT_EQ(store.count(Kind::Rigid), 0u);
    EXPECT_EQ(store.count(Kind::Ghost), 1u);

    store.kind()[0] = Kind::Rigid;  // re-labelling is seen by count()
    EXPECT_EQ(store.count(Kind::Fluid), 3u);
    EXPECT_EQ(store.count(Kind::Rigid), 1u);

    store.remove_if([&](std::size_t i) { return store.kind()[i] == Kind::Wall; });
    EXPECT_EQ(store.count(Kind::Wall), 0u);
    EXPECT_EQ(store.size(), 5u);
}

TEST(ParticleStore, KindNames) {
    EXPECT_STREQ(swell::to_string(Kind::Fluid), "fluid");
    EXPECT_STREQ(swell::to_string(Kind::Wall), "wall");
    EXPECT_STREQ(swell::to_string(Kind::Rigid), "rigid");
    EXPECT_STREQ(swell::to_string(Kind::Ghost), "ghost");
}

TEST(ParticleStore, RestoreRebuildsFieldsFromColumns) {
    ParticleStore original(3);
    original.declare_scalar("density", 1000.0);
    original.declare_vector("velocity");
    original.add_points(3, Kind::Fluid);
    original.remove_if([](std::size_t i) { return i == 1; });
    original.scalar("density")[1] = 999.0;
    original.set_vector_at("velocity", 0, Eigen::Vector3d(1, 2, 3));

    ParticleStore copy(3);
    copy.restore(std::vector<Kind>(original.kind(), original.kind() + original.size()),
                 std::vector<std::uint64_t>(original.id(), original.id() + original.size()),
                 original.next_id(), original.columns());
    EXPECT_EQ(copy.size(), 2u);
    EXPECT_EQ(copy.next_id(), 3u);
    EXPECT_EQ(copy.field_names(), original.field_names());
    EXPECT_TRUE(copy.is_vector("velocity"));
    EXPECT_FALSE(copy.is_vector("density"));
    EXPECT_EQ(copy.id()[1], 2u);
    EXPECT_EQ(copy.scalar("density")[1], 999.0);
    EXPECT_EQ(copy.vector_at("velocity", 0), Eigen::Vector3d(1, 2, 3));
    // The restored initial values apply to points added afterwards, with fresh ids.
    copy.add_points(1, Kind::Fluid);
    EXPECT_EQ(copy.scalar("density")[2], 1000.0);
    EXPECT_EQ(copy.id()[2], 3u);
}

TEST(ParticleStore, RefusesAFieldNameWithADot) {
    // Column names are "field" or "field.axis", so a '.' in a field's name would
    // make a restored store's shapes ambiguous ("wave.height" as vector "wave").
    ParticleStore store(3);
    EXPECT_THROW(store.declare_scalar("wave.height"), std::invalid_argument);
    EXPECT_THROW(store.declare_vector("wave.velocity"), std::invalid_argument);
    EXPECT_THROW(store.declare_scalar(""), std::invalid_argument);
    EXPECT_FALSE(store.has("wave.height"));
}
