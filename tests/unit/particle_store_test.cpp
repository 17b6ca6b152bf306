#include <gtest/gtest.h>

#include "swell/particle_store.hpp"

using swell::Kind;
using swell::ParticleStore;

TEST(ParticleStore, TwoDimensionalStoreHasNoThirdComponent) {
    ParticleStore store(2);
    store.declare_vector("velocity");
    EXPECT_EQ(store.columns().count("velocity.2"), 0u);
    EXPECT_EQ(store.columns().count("velocity.1"), 1u);
    EXPECT_EQ(store.vector("velocity").c[2], nullptr);
}
