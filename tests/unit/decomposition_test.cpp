// Recursive coordinate bisection and the halo plan, against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "parallel/coordinate_bisection.hpp"
#include "parallel/halo_plan.hpp"

namespace swell {
namespace {

// n points scattered in [0, 3) x [0, 1) x [0, 2) (a 2D cloud leaves z at 0).
struct Cloud {
    std::vector<double> c[3];
    const double* x[3];
    Cloud(std::size_t n, int dimension, unsigned seed) {
        std::mt19937 random(seed);
        const double side[3] = {3, 1, 2};
        for (int a = 0; a < 3; ++a) {
            std::uniform_real_distribution<double> u(0, a < dimension ? side[a] : 0);
            c[a].resize(n);
            for (auto& v : c[a])
                v = a < dimension ? u(random) : 0.0;
            x[a] = c[a].data();
        }
    }
    Eigen::Vector3d at(std::size_t i) const { return {c[0][i], c[1][i], c[2][i]}; }
};

const Eigen::Vector3d domain_min(0, 0, 0), domain_max(3, 1, 2);

TEST(CoordinateBisection, GivesEveryPointToTheOneBoxThatHoldsIt) {
    for (int dimension : {2, 3})
        for (int parts = 1; parts <= 7; ++parts) {
            const Cloud cloud(2000, dimension, 7u + static_cast<unsigned>(parts));
            const Decomposition d = bisect_coordinates(cloud.x, dimension, 2000, nullptr, parts,
                                                       domain_min, domain_max);
            ASSERT_EQ(d.boxes.size(), static_cast<std::size_t>(parts));
            for (std::size_t i = 0; i < 2000; ++i) {
                int holders = 0;
                for (const Subdomain& box : d.boxes)
                    holders += box.holds(cloud.at(i), dimension) ? 1 : 0;
                ASSERT_EQ(holders, 1) << "point " << i << ", " << parts << " parts";
                ASSERT_TRUE(
                    d.boxes[static_cast<std::size_t>(d.owner[i])].holds(cloud.at(i), dimension));
                ASSERT_EQ(d.owner_of(cloud.at(i)), d.owner[i]);
            }
        }
}

TEST(CoordinateBisection, TilesTheDomain) {
    const Cloud cloud(500, 3, 3);
    const Decomposition d = bisect_coordinates(cloud.x, 3, 500, nullptr, 5, domain_min, domain_max);
    double volume = 0;
    for (const Subdomain& box : d.boxes)
        volume += (box.max - box.min).prod();
    EXPECT_NEAR(volume, 6.0, 1e-12);  // and no two overlap: each point above has one holder
}

TEST(CoordinateBisection, SharesTheWorkEvenly) {
    // Uniform weights: each of `parts` boxes within one point of n / parts
    // per cut level (ceil(log2 parts) levels).
    const std::size_t n = 10000;
    const Cloud cloud(n, 3, 11);
    for (int parts : {2, 3, 4, 5, 8}) {
        const Decomposition d =
            bisect_coordinates(cloud.x, 3, n, nullptr, parts, domain_min, domain_max);
        std::vector<std::size_t> count(static_cast<std::size_t>(parts), 0);
        for (int o : d.owner)
            ++count[static_cast<std::size_t>(o)];
        for (std::size_t c : count)
            EXPECT_LE(std::abs(static_cast<double>(c) - static_cast<double>(n) / parts), 4.0)
                << parts << " parts";
    }
    // Weights: the points of x < 1 weigh 3, the rest 1; two parts then cut
    // where the weight, not the count, is halved.
    std::vector<std::uint32_t> weight(n);
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < n; ++i)
        total += weight[i] = cloud.c[0][i] < 1 ? 3 : 1;
    const Decomposition d =
        bisect_coordinates(cloud.x, 3, n, weight.data(), 2, domain_min, domain_max);
    std::uint64_t below = 0;
    for (std::size_t i = 0; i < n; ++i)
        below += d.owner[i] == 0 ? weight[i] : 0;
    EXPECT_LE(std::abs(static_cast<double>(below) - total / 2.0), 3.0);
    EXPECT_LT(d.boxes[0].max[0], 1.0);  // half the weight lies below x = 1
}

TEST(CoordinateBisection, DoesNotDependOnThePointsOrder) {
    const std::size_t n = 3000;
    Cloud cloud(n, 3, 5);
    // Rounded coordinates: many points share one, as a lattice's do.
    for (auto& column : cloud.c)
        for (auto& v : column)
            v = std::round(v * 20) / 20 * 0.999;
    const Decomposition d = bisect_coordinates(cloud.x, 3, n, nullptr, 3, domain_min, domain_max);
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937(1));
    Cloud shuffled = cloud;
    for (int a = 0; a < 3; ++a) {
        for (std::size_t k = 0; k < n; ++k)
            shuffled.c[a][k] = cloud.c[a][order[k]];
        shuffled.x[a] = shuffled.c[a].data();
    }
    const Decomposition e =
        bisect_coordinates(shuffled.x, 3, n, nullptr, 3, domain_min, domain_max);
    for (std::size_t r = 0; r < 3; ++r) {
        EXPECT_EQ(d.boxes[r].min, e.boxes[r].min);
        EXPECT_EQ(d.boxes[r].max, e.boxes[r].max);
    }
    for (std::size_t k = 0; k < n; ++k)
        ASSERT_EQ(e.owner[k], d.owner[order[k]]);
}

TEST(CoordinateBisection, RefusesAPointOutsideTheDomain) {
    Cloud cloud(10, 3, 2);
    cloud.c[1][4] = 1.5;
    EXPECT_THROW(bisect_coordinates(cloud.x, 3, 10, nullptr, 2, domain_min, domain_max),
                 std::invalid_argument);
}

TEST(HaloPlan, SendsExactlyThePointsWithinOneRadiusOfAnotherBox) {
    const std::size_t n = 4000;
    const Cloud cloud(n, 3, 9);
    const Decomposition d = bisect_coordinates(cloud.x, 3, n, nullptr, 4, domain_min, domain_max);
    const double radius = 0.12;
    for (const std::array<double, 3> period :
         {std::array<double, 3>{0, 0, 0}, std::array<double, 3>{3, 0, 0}}) {
        for (int rank = 0; rank < 4; ++rank) {
            const HaloPlan plan = plan_halo(d, rank, cloud.x, 3, radius, period);
            for (int r = 0; r < 4; ++r) {
                // Brute force: some point of box r within radius, every image tried.
                std::vector<std::uint32_t> expected;
                const Subdomain& box = d.boxes[static_cast<std::size_t>(r)];
                for (std::size_t i = 0; i < n; ++i) {
                    if (d.owner[i] != rank || r == rank)
                        continue;
                    bool near = false;
                    for (double shift : {-period[0], 0.0, period[0]}) {
                        Eigen::Vector3d p = cloud.at(i);
                        p[0] += shift;
                        const Eigen::Vector3d nearest = p.cwiseMax(box.min).cwiseMin(box.max);
                        near = near || (p - nearest).norm() <= radius;
                    }
                    if (near)
                        expected.push_back(static_cast<std::uint32_t>(i));
                }
                EXPECT_EQ(plan.sends[static_cast<std::size_t>(r)], expected)
                    << "rank " << rank << " to " << r << ", period " << period[0];
            }
        }
    }
    // Across the seam: with x periodic, the first box (x from 0) gets points
    // from the far end, x > 3 - radius, that it does not get without.
    const int first = d.owner_of({0.01, 0.5, 1.0});
    const int last = d.owner_of({2.99, 0.5, 1.0});
    ASSERT_NE(first, last);
    const HaloPlan open = plan_halo(d, last, cloud.x, 3, radius, {0, 0, 0});
    const HaloPlan seam = plan_halo(d, last, cloud.x, 3, radius, {3, 0, 0});
    EXPECT_GT(seam.sends[static_cast<std::size_t>(first)].size(),
              open.sends[static_cast<std::size_t>(first)].size());
}

}  // namespace
}  // namespace swell
