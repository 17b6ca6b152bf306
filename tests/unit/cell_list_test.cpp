#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "neighbors/cell_list.hpp"
#include "neighbors/neighbour_list.hpp"
#include "swell/domain.hpp"
#include "swell/particle_store.hpp"

using swell::CellList;
using swell::Domain;
using swell::Kind;
using swell::ParticleStore;

namespace {

// A uniform double in [0, 1) from the 53 high bits of a fixed-seed engine, so
// the points are the same with every standard library.
class Uniform {
  public:
    explicit Uniform(std::uint64_t seed) : engine_(seed) {}
    double operator()() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  private:
    std::mt19937_64 engine_;
};

// n random points inside [domain.min, domain.max], plus points on the faces of
// the box (where the periodic wrap and the clamping of cell coordinates act).
ParticleStore random_points(const Domain& domain, std::size_t n, std::uint64_t seed) {
    const int dim = domain.dimension;
    ParticleStore store(dim);
    Uniform uniform(seed);
    std::vector<Eigen::Vector3d> points;
    for (std::size_t i = 0; i < n; ++i) {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        for (int d = 0; d < dim; ++d)
            p[d] = domain.min[d] + uniform() * (domain.max[d] - domain.min[d]);
        points.push_back(p);
    }
    for (int d = 0; d < dim; ++d)
        for (double face : {domain.min[d], domain.max[d]}) {
            Eigen::Vector3d p = 0.5 * (domain.min + domain.max);
            if (dim == 2)
                p[2] = 0;
            p[d] = face;
            points.push_back(p);
        }
    store.add_points(points.size(), Kind::Fluid);
    for (std::size_t i = 0; i < points.size(); ++i)
        store.set_vector_at("position", i, points[i]);
    return store;
}

struct Offset {
    double dx, dy, dz, r;
};
using NeighbourMap = std::map<std::pair<std::size_t, std::size_t>, Offset>;  // (i, j) -> r_i - r_j

// Every pair i != j closer than radius, dx by the minimum image on periodic axes.
NeighbourMap brute_force(const ParticleStore& store, const Domain& domain, double radius) {
    NeighbourMap pairs;
    const int dim = store.dimension();
    for (std::size_t i = 0; i < store.size(); ++i)
        for (std::size_t j = 0; j < store.size(); ++j) {
            if (i == j)
                continue;
            const Eigen::Vector3d xi = store.vector_at("position", i);
            const Eigen::Vector3d xj = store.vector_at("position", j);
            double delta[3] = {0, 0, 0};
            for (int d = 0; d < dim; ++d) {
                delta[d] = xi[d] - xj[d];
                if (domain.periodic[d]) {
                    const double period = domain.length(d);
                    if (delta[d] > 0.5 * period)
                        delta[d] -= period;
                    if (delta[d] < -0.5 * period)
                        delta[d] += period;
                }
            }
            const double r2 = delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2];
            if (r2 < radius * radius)
                pairs[{i, j}] = {delta[0], delta[1], delta[2], std::sqrt(r2)};
        }
    return pairs;
}

// The cell list's answer (its search for each point, offsets formed as the
// pair loops form them); fails the test if a pair is reported twice.
NeighbourMap from_cell_list(const ParticleStore& store, const Domain& domain, double radius) {
    CellList cells;
    cells.build(store, domain, radius);
    const swell::ConstVectorColumns x = store.vector("position");
    const swell::MinimumImage image = cells.image();
    const int dim = store.dimension();
    NeighbourMap pairs;
    std::vector<std::uint32_t> found;
    for (std::size_t i = 0; i < store.size(); ++i) {
        found.clear();
        cells.append_neighbours(i, found);
        for (const std::size_t j : found) {
            double dx = x.c[0][i] - x.c[0][j], dy = x.c[1][i] - x.c[1][j];
            double dz = dim == 3 ? x.c[2][i] - x.c[2][j] : 0.0;
            image.apply(dx, dy, dz);
            const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
            const bool fresh = pairs.emplace(std::make_pair(i, j), Offset{dx, dy, dz, r}).second;
            EXPECT_TRUE(fresh) << "pair (" << i << ", " << j << ") visited twice";
        }
    }
    return pairs;
}

// The neighbour list's answer, with r_i - r_j formed as the pair loops form it
// (positions, then the minimum image); fails the test if a pair is listed twice.
NeighbourMap from_neighbour_list(const ParticleStore& store, const Domain& domain, double radius) {
    CellList cells;
    cells.build(store, domain, radius);
    swell::NeighbourList list;
    std::array<bool, swell::kind_count> rows{};
    rows.fill(true);
    list.build(cells, store, rows);
    const swell::ConstVectorColumns x = store.vector("position");
    const int dim = store.dimension();
    NeighbourMap pairs;
    for (std::size_t i = 0; i < store.size(); ++i)
        for (const std::uint32_t* it = list.begin(i); it != list.end(i); ++it) {
            const std::size_t j = *it;
            double dx = x.c[0][i] - x.c[0][j], dy = x.c[1][i] - x.c[1][j];
            double dz = dim == 3 ? x.c[2][i] - x.c[2][j] : 0.0;
            list.image().apply(dx, dy, dz);
            const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
            const bool fresh = pairs.emplace(std::make_pair(i, j), Offset{dx, dy, dz, r}).second;
            EXPECT_TRUE(fresh) << "pair (" << i << ", " << j << ") listed twice";
        }
    EXPECT_EQ(list.pair_count(), pairs.size());
    return pairs;
}

void expect_same_pairs(const NeighbourMap& expected, const NeighbourMap& found,
                       const ParticleStore& store) {
    // The comparison is only meaningful if there are pairs, and wrapped ones when periodic.
    ASSERT_GT(expected.size(), store.size()) << "too few pairs for a meaningful comparison";

    for (const auto& [pair, offset] : expected)
        EXPECT_TRUE(found.count(pair))
            << "missed pair (" << pair.first << ", " << pair.second << ") at r = " << offset.r;
    for (const auto& [pair, offset] : found)
        EXPECT_TRUE(expected.count(pair))
            << "extra pair (" << pair.first << ", " << pair.second << ") at r = " << offset.r;
    ASSERT_EQ(found.size(), expected.size());

    // The reported offsets are r_i - r_j (minimum image): coordinates are O(1),
    // so the two ways of forming the difference agree to a few ulps.
    for (const auto& [pair, offset] : expected) {
        const Offset& got = found.at(pair);
        EXPECT_NEAR(got.dx, offset.dx, 1e-14);
        EXPECT_NEAR(got.dy, offset.dy, 1e-14);
        EXPECT_NEAR(got.dz, offset.dz, 1e-14);
        EXPECT_NEAR(got.r, offset.r, 1e-14);
    }
}

void expect_same_neighbours(const ParticleStore& store, const Domain& domain, double radius) {
    const NeighbourMap expected = brute_force(store, domain, radius);
    for (const bool listed : {false, true}) {
        SCOPED_TRACE(listed ? "neighbour list" : "cell list");
        const NeighbourMap found = listed ? from_neighbour_list(store, domain, radius)
                                          : from_cell_list(store, domain, radius);
        expect_same_pairs(expected, found, store);
    }
}

std::size_t wrapped_pairs(const ParticleStore& store, const Domain& domain, double radius) {
    std::size_t wrapped = 0;
    for (const auto& [pair, offset] : brute_force(store, domain, radius)) {
        const Eigen::Vector3d direct =
            store.vector_at("position", pair.first) - store.vector_at("position", pair.second);
        if (std::abs(direct[0] - offset.dx) > 1e-12 || std::abs(direct[1] - offset.dy) > 1e-12 ||
            std::abs(direct[2] - offset.dz) > 1e-12)
            ++wrapped;
    }
    return wrapped;
}

Domain box(int dimension) {
    Domain domain;
    domain.dimension = dimension;
    domain.min = Eigen::Vector3d(-0.3, 0.1, 2.0);
    domain.max = Eigen::Vector3d(0.7, 0.9, 2.6);
    if (dimension == 2)
        domain.min[2] = domain.max[2] = 0;
    return domain;
}

}  // namespace

TEST(CellList, FindsTheBruteForceNeighbours3D) {
    const Domain domain = box(3);
    const ParticleStore store = random_points(domain, 500, 12345);
    expect_same_neighbours(store, domain, 0.15);
}

TEST(CellList, FindsTheBruteForceNeighboursForSeveralRadii3D) {
    const Domain domain = box(3);
    const ParticleStore store = random_points(domain, 500, 777);
    // Radii that divide the box sides unevenly, and one wider than a whole side.
    for (double radius : {0.09, 0.111, 0.2, 0.7}) {
        SCOPED_TRACE(radius);
        expect_same_neighbours(store, domain, radius);
    }
}

TEST(CellList, PeriodicXUsesTheMinimumImage3D) {
    Domain domain = box(3);
    domain.periodic[0] = true;  // period 1.0 >= 3 * 0.15
    const ParticleStore store = random_points(domain, 500, 2024);
    ASSERT_GT(wrapped_pairs(store, domain, 0.15), 0u) << "no pair crosses the periodic face";
    expect_same_neighbours(store, domain, 0.15);
}

TEST(CellList, PeriodicOnEveryAxis3D) {
    Domain domain = box(3);
    domain.periodic = {true, true, true};
    // 0.6 / 0.19 = 3.16: three cells on z, each a little wider than the radius.
    const ParticleStore store = random_points(domain, 500, 99);
    ASSERT_GT(wrapped_pairs(store, domain, 0.19), 0u);
    expect_same_neighbours(store, domain, 0.19);
}

TEST(CellList, PeriodicAxisExactlyThreeRadiiLong) {
    Domain domain = box(3);
    domain.periodic[2] = true;  // z: 0.6 long, radius 0.2 gives exactly 3 cells
    const ParticleStore store = random_points(domain, 500, 31);
    expect_same_neighbours(store, domain, 0.2);
}

TEST(CellList, PeriodicAxisOfExactlyThreeRadiiWrittenAsDecimals) {
    // A periodic axis of exactly 3 radii written in decimals (0.6 / 0.2 =
    // 2.9999999999999996 in doubles) must be accepted: the contract is "at least 3 radii".
    ASSERT_LT(0.6 / 0.2, 3.0);  // the premise
    Domain domain;
    domain.dimension = 3;
    domain.min = Eigen::Vector3d(0, 0, 0);
    domain.max = Eigen::Vector3d(1, 0.6, 1);
    domain.periodic[1] = true;
    const ParticleStore store = random_points(domain, 500, 606);
    CellList cells;
    ASSERT_NO_THROW(cells.build(store, domain, 0.2));
    expect_same_neighbours(store, domain, 0.2);
}

TEST(CellList, RefusesAPeriodicAxisShorterThanThreeRadii) {
    Domain domain = box(3);
    domain.periodic[1] = true;  // 0.8 long
    const ParticleStore store = random_points(domain, 50, 5);
    CellList cells;
    EXPECT_THROW(cells.build(store, domain, 0.3), std::runtime_error);
    EXPECT_NO_THROW(cells.build(store, domain, 0.8 / 3.0 * (1 - 1e-9)));
}

TEST(CellList, FindsTheBruteForceNeighbours2D) {
    const Domain domain = box(2);
    const ParticleStore store = random_points(domain, 500, 4242);
    expect_same_neighbours(store, domain, 0.08);
}

TEST(CellList, PeriodicXUsesTheMinimumImage2D) {
    Domain domain = box(2);
    domain.periodic[0] = true;
    const ParticleStore store = random_points(domain, 500, 8);
    ASSERT_GT(wrapped_pairs(store, domain, 0.08), 0u);
    expect_same_neighbours(store, domain, 0.08);
}

TEST(CellList, PeriodicOnBothAxes2D) {
    Domain domain = box(2);
    domain.periodic = {true, true, false};
    const ParticleStore store = random_points(domain, 500, 1);
    ASSERT_GT(wrapped_pairs(store, domain, 0.1), 0u);
    expect_same_neighbours(store, domain, 0.1);
}

TEST(CellList, NeighbourAtExactlyTheRadiusIsExcluded) {
    // r < radius, strictly: two points 0.25 apart (exact in binary) are not
    // neighbours at radius 0.25 but are at the next representable radius.
    ParticleStore store(2);
    store.add_points(2, Kind::Fluid);
    store.set_vector_at("position", 0, Eigen::Vector3d(0.0, 0.0, 0.0));
    store.set_vector_at("position", 1, Eigen::Vector3d(0.25, 0.0, 0.0));
    Domain domain;
    domain.dimension = 2;
    auto count = [&](double radius) {
        CellList cells;
        cells.build(store, domain, radius);
        std::vector<std::uint32_t> found;
        cells.append_neighbours(0, found);
        return static_cast<int>(found.size());
    };
    EXPECT_EQ(count(0.25), 0);
    EXPECT_EQ(count(std::nextafter(0.25, 1.0)), 1);
}

TEST(CellList, EmptyStoreBuilds) {
    ParticleStore store(3);
    CellList cells;
    EXPECT_NO_THROW(cells.build(store, box(3), 0.1));
    EXPECT_EQ(cells.cell_count(), 1u);  // one cell per non-periodic axis when there are no points
}

// After the store is put into cell order, follow_cell_order() must leave the
// cell list exactly as a fresh build of the permuted store would: the same
// neighbours of every point, in the same order (the pair sums' order, hence
// their rounding, depends on it), across a periodic face too.
TEST(CellList, FollowingTheCellOrderEqualsRebuilding) {
    for (const int dimension : {2, 3}) {
        SCOPED_TRACE(dimension);
        Domain domain = box(dimension);
        domain.periodic[0] = true;
        ParticleStore followed = random_points(domain, 700, 4242);
        CellList cells;
        cells.build(followed, domain, 0.15);
        followed.permute(cells.cell_order());
        cells.follow_cell_order();
        CellList rebuilt;
        rebuilt.build(followed, domain, 0.15);
        std::vector<std::uint32_t> a, b;
        std::size_t pairs = 0;
        for (std::size_t i = 0; i < followed.size(); ++i) {
            a.clear();
            b.clear();
            cells.append_neighbours(i, a);
            rebuilt.append_neighbours(i, b);
            ASSERT_EQ(a, b) << "point " << i;
            pairs += a.size();
        }
        EXPECT_GT(pairs, followed.size());  // the points do have neighbours
        EXPECT_EQ(cells.cell_order(), rebuilt.cell_order());
    }
}

// The neighbour list keeps its buffers between steps and treats what lies past
// a block's rows as scratch: a second build over a store with fewer pairs must
// list exactly its pairs (nothing left over from the first), and the pairs'
// numbering (first_pair, where the forces pass leaves F(r) for continuity) must
// run row after row without gaps.
namespace {
// Lists every point's row from `cells` built over `store` (rows for every kind).
void list_all_rows(swell::NeighbourList& list, CellList& cells, const ParticleStore& store,
                   const Domain& domain, double radius) {
    std::array<bool, swell::kind_count> rows{};
    rows.fill(true);
    cells.build(store, domain, radius);
    list.build(cells, store, rows);
}
}  // namespace

TEST(NeighbourList, ReusedBuffersHoldOnlyTheLatestPairsNumberedRowAfterRow) {
    const Domain domain = box(3);
    const double radius = 0.12;
    const ParticleStore dense = random_points(domain, 4000, 7);
    const ParticleStore sparse = random_points(domain, 1500, 8);
    CellList cells;
    swell::NeighbourList list;
    list_all_rows(list, cells, dense, domain, radius);
    const std::size_t dense_pairs = list.pair_count();
    list_all_rows(list, cells, sparse, domain, radius);
    ASSERT_LT(list.pair_count(), dense_pairs);

    const NeighbourMap expected = brute_force(sparse, domain, radius);
    ASSERT_EQ(list.pair_count(), expected.size());
    std::size_t next = 0;
    for (std::size_t i = 0; i < sparse.size(); ++i) {
        EXPECT_EQ(list.first_pair(i), next) << "point " << i;
        for (const std::uint32_t* it = list.begin(i); it != list.end(i); ++it)
            EXPECT_TRUE(expected.count({i, *it})) << "pair (" << i << ", " << *it << ")";
        next += static_cast<std::size_t>(list.end(i) - list.begin(i));
    }
    EXPECT_EQ(next, list.pair_count());
}

// A wall's row lists no other wall (no phase reads such a pair); every other
// row, and a wall's non-wall neighbours, are the brute force's. Run in 2D and
// 3D, with a third of the points walls, so that both the AVX-512 and the
// portable search meet walls among their candidates.
TEST(NeighbourList, AWallsRowHoldsNoOtherWall) {
    for (int dim : {2, 3}) {
        const Domain domain = box(dim);
        const double radius = dim == 3 ? 0.12 : 0.06;
        ParticleStore store = random_points(domain, 3000, 11);
        swell::Kind* kind = store.kind();
        for (std::size_t i = 0; i < store.size(); i += 3)
            kind[i] = swell::Kind::Wall;
        CellList cells;
        swell::NeighbourList list;
        list_all_rows(list, cells, store, domain, radius);

        std::size_t expected_pairs = 0, wall_wall_left_out = 0;
        for (const auto& [pair, offset] : brute_force(store, domain, radius)) {
            const bool wall_wall =
                kind[pair.first] == swell::Kind::Wall && kind[pair.second] == swell::Kind::Wall;
            wall_wall_left_out += wall_wall ? 1 : 0;
            expected_pairs += wall_wall ? 0 : 1;
        }
        ASSERT_GT(wall_wall_left_out, 0u);
        EXPECT_EQ(list.pair_count(), expected_pairs) << dim << "D";
        std::size_t walls_in_fluid_rows = 0;
        for (std::size_t i = 0; i < store.size(); ++i)
            for (const std::uint32_t* it = list.begin(i); it != list.end(i); ++it) {
                if (kind[i] == swell::Kind::Wall)
                    EXPECT_NE(kind[*it], swell::Kind::Wall) << "pair (" << i << ", " << *it << ")";
                else
                    walls_in_fluid_rows += kind[*it] == swell::Kind::Wall ? 1 : 0;
            }
        EXPECT_GT(walls_in_fluid_rows, 0u);
    }
}
