#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

#include "geometry/lattice.hpp"

using swell::fill_box;

namespace {

// The distinct values of one coordinate, in increasing order.
std::vector<double> axis_values(const std::vector<Eigen::Vector3d>& points, int axis) {
    std::set<double> values;
    for (const auto& p : points)
        values.insert(p[axis]);
    return {values.begin(), values.end()};
}

// min + spacing * (k + 1/2), k = 0 .. n-1, computed the way the contract states it.
std::vector<double> layer_centres(double min, double spacing, int n) {
    std::vector<double> values;
    for (int k = 0; k < n; ++k)
        values.push_back(min + spacing * (k + 0.5));
    return values;
}

}  // namespace

TEST(FillBox, WholeNumberOfSpacingsDespiteRounding) {
    // Sides whose quotient by the spacing rounds just below the whole number
    // must not lose a layer: 0.58 / 0.02 = 28.999999999999996, 0.7 / 0.1 = 6.999999999999999.
    ASSERT_LT(0.58 / 0.02, 29.0);  // the premises of the test
    ASSERT_LT(0.7 / 0.1, 7.0);
    EXPECT_EQ(axis_values(
                  fill_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.58, 0.02, 0.02), 0.02, 3), 0)
                  .size(),
              29u);
    EXPECT_EQ(
        axis_values(fill_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.7, 0.1, 0.1), 0.1, 3), 0)
            .size(),
        7u);
    // 0.18 / 0.02 (which rounds to exactly 9) gives 9 layers; the other sides 5 and 3.
    const auto points =
        fill_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.18, 0.1, 0.06), 0.02, 3);
    EXPECT_EQ(axis_values(points, 0).size(), 9u);
    EXPECT_EQ(axis_values(points, 1).size(), 5u);
    EXPECT_EQ(axis_values(points, 2).size(), 3u);
    EXPECT_EQ(points.size(), 9u * 5u * 3u);
}

TEST(FillBox, ManySidesThatAreWholeNumbersOfSpacings) {
    // Every side n * spacing, for sides whose quotient rounds below n and above it.
    for (double spacing : {0.02, 0.01, 0.1, 0.003}) {
        for (int n = 1; n <= 60; ++n) {
            const double side = n * spacing;
            const auto points =
                fill_box(Eigen::Vector3d(-0.06, 0, 0),
                         Eigen::Vector3d(-0.06 + side, spacing, spacing), spacing, 3);
            EXPECT_EQ(axis_values(points, 0).size(), static_cast<std::size_t>(n))
                << "side " << side << " spacing " << spacing;
        }
    }
}

TEST(FillBox, PointsSitAtTheCentresOfTheirCells) {
    const Eigen::Vector3d min(-0.06, 1.5, -2.0), max(0.12, 1.58, -1.96);
    const double dx = 0.02;
    const auto points = fill_box(min, max, dx, 3);
    EXPECT_EQ(axis_values(points, 0), layer_centres(min[0], dx, 9));
    EXPECT_EQ(axis_values(points, 1), layer_centres(min[1], dx, 4));
    EXPECT_EQ(axis_values(points, 2), layer_centres(min[2], dx, 2));
    ASSERT_EQ(points.size(), 9u * 4u * 2u);
    // Every point's cell [p - dx/2, p + dx/2] lies in the box (to rounding: the
    // coordinates are O(1), so 1e-12 is thousands of ulps and far below dx).
    for (const auto& p : points)
        for (int d = 0; d < 3; ++d) {
            EXPECT_GE(p[d] - 0.5 * dx, min[d] - 1e-12);
            EXPECT_LE(p[d] + 0.5 * dx, max[d] + 1e-12);
        }
}

TEST(FillBox, EveryLatticePointAppearsOnce) {
    const auto points =
        fill_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0.08, 0.06), 0.02, 3);
    std::set<std::vector<double>> distinct;
    for (const auto& p : points)
        distinct.insert({p[0], p[1], p[2]});
    EXPECT_EQ(distinct.size(), points.size());
    EXPECT_EQ(points.size(), 5u * 4u * 3u);
}

TEST(FillBox, PartialSpacingIsLeftEmpty) {
    // 0.19 = 9.5 spacings: 9 whole cells, the half cell gets no point.
    const auto points =
        fill_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.19, 0.02, 0.02), 0.02, 3);
    EXPECT_EQ(axis_values(points, 0), layer_centres(0.0, 0.02, 9));
    // A box thinner than one spacing holds nothing.
    EXPECT_TRUE(
        fill_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.19, 0.019, 0.02), 0.02, 3).empty());
}

TEST(FillBox, TwoDimensionsIgnoreZ) {
    // A flat z extent (or any z extent) neither removes nor multiplies points in 2D.
    const auto flat = fill_box(Eigen::Vector3d(0, 0, 5), Eigen::Vector3d(0.18, 0.1, 5), 0.02, 2);
    const auto thick = fill_box(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0.18, 0.1, 1), 0.02, 2);
    EXPECT_EQ(flat.size(), 9u * 5u);
    EXPECT_EQ(thick.size(), 9u * 5u);
    for (const auto& p : flat)
        EXPECT_EQ(p[2], 0.0);
    for (const auto& p : thick)
        EXPECT_EQ(p[2], 0.0);
    EXPECT_EQ(axis_values(flat, 0), layer_centres(0.0, 0.02, 9));
    EXPECT_EQ(axis_values(flat, 1), layer_centres(0.0, 0.02, 5));
}

TEST(FillBox, InvertedBoxHoldsNoPoint) {
    // An inverted box (max < min on one axis) holds no point; it must not throw.
    std::vector<Eigen::Vector3d> points;
    ASSERT_NO_THROW(
        points = fill_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-0.1, 0.1, 0.1), 0.02, 3));
    EXPECT_TRUE(points.empty());
}
