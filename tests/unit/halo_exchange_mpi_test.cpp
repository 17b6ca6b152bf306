// Run under mpirun (1-4 ranks): the halo that coordinate bisection and the
// halo plan give, exchanged through Ranks, lets every rank form the sums of
// its own points exactly as one process forms them, byte for byte, when
// the neighbours are summed in the order of their global ids
// (docs/parallel.md, "Rank-independent sums").
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include "parallel/coordinate_bisection.hpp"
#include "parallel/halo_plan.hpp"
#include "parallel/ranks.hpp"

namespace swell {
namespace {

const Ranks* world = nullptr;

// A jittered lattice in [0, 2) x [0, 1) x [0, 1), spacing 0.1, the same on
// every rank (the seed is fixed): as a scene's points are at the start.
struct Cloud {
    std::vector<double> c[3], value;
    const double* x[3];
    Cloud() {
        std::mt19937 random(42);
        std::uniform_real_distribution<double> jitter(-0.03, 0.03), v(990, 1010);
        for (int i = 0; i < 20; ++i)
            for (int j = 0; j < 10; ++j)
                for (int k = 0; k < 10; ++k) {
                    c[0].push_back(0.05 + 0.1 * i + jitter(random));
                    c[1].push_back(0.05 + 0.1 * j + jitter(random));
                    c[2].push_back(0.05 + 0.1 * k + jitter(random));
                    value.push_back(v(random));
                }
        for (int a = 0; a < 3; ++a)
            x[a] = c[a].data();
    }
    std::size_t size() const { return value.size(); }
};

constexpr double radius = 0.2;

// Wendland's shape of the distance between a and b, the nearest image
// across a periodic x of length period (0: none).
double weight(const double a[3], const double b[3], double period) {
    double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    if (period > 0)
        d[0] -= period * std::nearbyint(d[0] / period);
    const double q = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / radius;
    return q < 1 ? std::pow(1 - q, 4) * (1 + 4 * q) : 0.0;
}

TEST(HaloExchange, EveryRankSumsItsPointsAsOneProcessDoes) {
    const Ranks& ranks = *world;
    const Cloud cloud;
    const std::size_t n = cloud.size();
    for (const double period : {0.0, 2.0}) {
        // One process: every point's sum over all points, in id order.
        std::vector<double> serial(n, 0.0);
        for (std::size_t i = 0; i < n; ++i) {
            const double xi[3] = {cloud.c[0][i], cloud.c[1][i], cloud.c[2][i]};
            for (std::size_t j = 0; j < n; ++j) {
                const double xj[3] = {cloud.c[0][j], cloud.c[1][j], cloud.c[2][j]};
                serial[i] += cloud.value[j] * weight(xi, xj, period);
            }
        }

        const Decomposition d =
            bisect_coordinates(cloud.x, 3, n, nullptr, ranks.size(), {0, 0, 0}, {2, 1, 1});
        const HaloPlan plan = plan_halo(d, ranks.rank(), cloud.x, 3, radius, {period, 0, 0});
        // What this rank sends each rank: ids, then x, y, z and the value.
        std::vector<std::vector<std::uint64_t>> ids(static_cast<std::size_t>(ranks.size()));
        std::vector<std::vector<double>> columns(static_cast<std::size_t>(ranks.size()));
        for (int r = 0; r < ranks.size(); ++r)
            for (const std::uint32_t i : plan.sends[static_cast<std::size_t>(r)]) {
                ids[static_cast<std::size_t>(r)].push_back(i);
                auto& out = columns[static_cast<std::size_t>(r)];
                out.insert(out.end(),
                           {cloud.c[0][i], cloud.c[1][i], cloud.c[2][i], cloud.value[i]});
            }
        const auto got_ids = ranks.exchange(ids);
        const auto got = ranks.exchange(columns);

        // This rank's points: its own, then the halo, as received.
        struct Point {
            std::uint64_t id;
            double x[3], value;
        };
        std::vector<Point> local;
        for (std::size_t i = 0; i < n; ++i)
            if (d.owner[i] == ranks.rank())
                local.push_back({i, {cloud.c[0][i], cloud.c[1][i], cloud.c[2][i]}, cloud.value[i]});
        const std::size_t owned = local.size();
        std::set<std::uint64_t> halo;
        for (int r = 0; r < ranks.size(); ++r) {
            const auto& from = got[static_cast<std::size_t>(r)];
            const auto& from_ids = got_ids[static_cast<std::size_t>(r)];
            ASSERT_EQ(from.size(), 4 * from_ids.size());
            for (std::size_t k = 0; k < from_ids.size(); ++k) {
                local.push_back({from_ids[k],
                                 {from[4 * k], from[4 * k + 1], from[4 * k + 2]},
                                 from[4 * k + 3]});
                halo.insert(from_ids[k]);
            }
        }
        // The halo is every other rank's point within one radius of this box.
        std::set<std::uint64_t> expected;
        const Subdomain& box = d.boxes[static_cast<std::size_t>(ranks.rank())];
        for (std::size_t i = 0; i < n; ++i) {
            const Eigen::Vector3d p(cloud.c[0][i], cloud.c[1][i], cloud.c[2][i]);
            if (d.owner[i] != ranks.rank() && distance_to(box, p, 3, {period, 0, 0}) <= radius)
                expected.insert(i);
        }
        EXPECT_EQ(halo, expected) << "rank " << ranks.rank() << ", period " << period;

        // Each own point's sum over the local points in id order: exactly the
        // one process's.
        std::sort(local.begin(), local.end(),
                  [](const Point& a, const Point& b) { return a.id < b.id; });
        std::size_t checked = 0, differ = 0;
        for (const Point& p : local) {
            if (d.owner[p.id] != ranks.rank())
                continue;
            double sum = 0;
            for (const Point& q : local)
                sum += q.value * weight(p.x, q.x, period);
            ++checked;
            differ += sum == serial[p.id] ? 0 : 1;
        }
        EXPECT_EQ(checked, owned);
        EXPECT_EQ(differ, 0u) << "of " << checked << " points on rank " << ranks.rank()
                              << ", period " << period;
        // And the ranks own every point once between them.
        const std::vector<double> counts = ranks.all_gather(static_cast<double>(owned));
        EXPECT_EQ(std::accumulate(counts.begin(), counts.end(), 0.0), static_cast<double>(n));
    }
}

TEST(Migration, HandsEveryPointThatLeftItsBoxToItsNewOwner) {
    // Each rank's own points move 0.15 m along x (a periodic x of length 2
    // wraps them); those that left the box go to the owner of their new
    // place, with their values. Afterwards each rank holds exactly the
    // points its box holds, each point once between the ranks.
    const Ranks& ranks = *world;
    const Cloud cloud;
    const std::size_t n = cloud.size();
    const Decomposition d =
        bisect_coordinates(cloud.x, 3, n, nullptr, ranks.size(), {0, 0, 0}, {2, 1, 1});
    std::vector<std::uint64_t> id;
    std::vector<double> c[3], value;
    for (std::size_t i = 0; i < n; ++i)
        if (d.owner[i] == ranks.rank()) {
            id.push_back(i);
            c[0].push_back(std::fmod(cloud.c[0][i] + 0.15, 2.0));
            c[1].push_back(cloud.c[1][i]);
            c[2].push_back(cloud.c[2][i]);
            value.push_back(cloud.value[i]);
        }
    const double* x[3] = {c[0].data(), c[1].data(), c[2].data()};
    const auto leaving = plan_migration(d, ranks.rank(), x, 3, id.size());
    std::vector<std::vector<std::uint64_t>> ids(static_cast<std::size_t>(ranks.size()));
    std::vector<std::vector<double>> columns(static_cast<std::size_t>(ranks.size()));
    std::vector<bool> gone(id.size(), false);
    for (int r = 0; r < ranks.size(); ++r)
        for (const std::uint32_t k : leaving[static_cast<std::size_t>(r)]) {
            ASSERT_NE(r, ranks.rank());
            ids[static_cast<std::size_t>(r)].push_back(id[k]);
            columns[static_cast<std::size_t>(r)].insert(columns[static_cast<std::size_t>(r)].end(),
                                                        {c[0][k], c[1][k], c[2][k], value[k]});
            gone[k] = true;
        }
    const auto got_ids = ranks.exchange(ids);
    const auto got = ranks.exchange(columns);
    std::set<std::uint64_t> held;
    for (std::size_t k = 0; k < id.size(); ++k)
        if (!gone[k])
            held.insert(id[k]);
    for (int r = 0; r < ranks.size(); ++r) {
        const auto& from_ids = got_ids[static_cast<std::size_t>(r)];
        const auto& from = got[static_cast<std::size_t>(r)];
        for (std::size_t k = 0; k < from_ids.size(); ++k) {
            const std::uint64_t i = from_ids[k];
            EXPECT_TRUE(held.insert(i).second) << "point " << i << " arrived twice";
            EXPECT_EQ(from[4 * k + 3], cloud.value[i]);
            EXPECT_EQ(from[4 * k], std::fmod(cloud.c[0][i] + 0.15, 2.0));
        }
    }
    std::set<std::uint64_t> expected;
    for (std::size_t i = 0; i < n; ++i)
        if (d.owner_of({std::fmod(cloud.c[0][i] + 0.15, 2.0), cloud.c[1][i], cloud.c[2][i]}) ==
            ranks.rank())
            expected.insert(i);
    EXPECT_EQ(held, expected) << "rank " << ranks.rank();
    const std::vector<double> counts = ranks.all_gather(static_cast<double>(held.size()));
    EXPECT_EQ(std::accumulate(counts.begin(), counts.end(), 0.0), static_cast<double>(n));
}

TEST(Ranks, AgreeToStopWhenAnyOneDoes) {
    const Ranks& ranks = *world;
    EXPECT_FALSE(ranks.any(false));
    EXPECT_TRUE(ranks.any(ranks.rank() == ranks.size() - 1));
    EXPECT_EQ(ranks.broadcast(ranks.root() ? "from the root" : "not this"), "from the root");
    const std::vector<double> all = ranks.all_gather(10.0 * ranks.rank());
    ASSERT_EQ(all.size(), static_cast<std::size_t>(ranks.size()));
    for (int r = 0; r < ranks.size(); ++r)
        EXPECT_EQ(all[static_cast<std::size_t>(r)], 10.0 * r);
}

}  // namespace
}  // namespace swell

int main(int argc, char** argv) {
    const swell::MpiSession mpi(argc, argv);
    swell::world = &mpi.ranks();
    testing::InitGoogleTest(&argc, argv);
    // Each rank runs every test; only the root prints them, and any rank's
    // failure fails the job (its exit code).
    if (!mpi.ranks().root())
        delete testing::UnitTest::GetInstance()->listeners().Release(
            testing::UnitTest::GetInstance()->listeners().default_result_printer());
    const int failed = RUN_ALL_TESTS();
    return mpi.ranks().any(failed != 0) ? 1 : 0;
}
