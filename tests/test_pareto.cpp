// Pareto dominance, non-dominated filtering and sorting, crowding distances, the exact 2-D
// hypervolume against hand-computed fronts, the knee, and the run's archive (optimizers/pareto.h,
// optimizers/pareto_archive.h).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "quadtune/optimizers/pareto.h"
#include "quadtune/optimizers/pareto_archive.h"

namespace quadtune {
namespace {

const double kUnit[2] = {1.0, 1.0};

TEST(Pareto, DominanceIsStrictInOneObjective) {
  const std::vector<double> a = {1, 2}, b = {1, 3}, c = {2, 1};
  EXPECT_TRUE(dominates(a, b));
  EXPECT_FALSE(dominates(b, a));
  EXPECT_FALSE(dominates(a, a));  // equal points do not dominate each other
  EXPECT_FALSE(dominates(a, c));
  EXPECT_FALSE(dominates(c, a));
}

TEST(Pareto, HypervolumeOfOnePointIsItsBox) {
  EXPECT_DOUBLE_EQ(hypervolume_2d(std::vector<double>{0.5, 0.5}, kUnit), 0.25);
  EXPECT_EQ(hypervolume_2d(std::vector<double>{}, kUnit), 0.0);
}

// Three boxes [0.2, 1] x [0.8, 1], [0.5, 1] x [0.5, 1], [0.8, 1] x [0.2, 1]: areas 0.16 + 0.25 +
// 0.16, pairwise overlaps 0.1, 0.1 and 0.04, the triple 0.04, so the union is 0.57 - 0.24 + 0.04.
TEST(Pareto, HypervolumeOfThreePointsIsTheUnionOfTheirBoxes) {
  const std::vector<double> front = {0.2, 0.8, 0.5, 0.5, 0.8, 0.2};
  EXPECT_NEAR(hypervolume_2d(front, kUnit), 0.37, 1e-15);
}

TEST(Pareto, DominatedRepeatedAndOutsidePointsAddNothing) {
  const std::vector<double> front = {0.2, 0.8, 0.5, 0.5, 0.8, 0.2};
  std::vector<double> noisy = {0.6, 0.6,   // dominated by (0.5, 0.5)
                               0.5, 0.5,   // a repeat
                               1.2, 0.1,   // beyond the reference in f0
                               1.0, 0.3,   // on the reference's edge
                               0.3, 1.0};  // on the other edge
  noisy.insert(noisy.end(), front.begin(), front.end());
  EXPECT_EQ(hypervolume_2d(noisy, kUnit), hypervolume_2d(front, kUnit));
}

// Against (4, 4): the strips 3 x 1, 2 x 1 and 1 x 1.
TEST(Pareto, HypervolumeAgainstAnyReference) {
  const std::vector<double> front = {3, 1, 1, 3, 2, 2};  // in any order
  const double reference[2] = {4, 4};
  EXPECT_EQ(hypervolume_2d(front, reference), 6.0);
  // Normalised by ideal (1, 1) and nadir (4, 4), the same set covers 6 / 9 of the unit box.
  const HypervolumeReference frame{{1, 1}, {4, 4}, "test", std::nullopt};
  EXPECT_DOUBLE_EQ(frame.hypervolume(front), 6.0 / 9.0);
  EXPECT_EQ(frame.validate(), "");
  EXPECT_NE((HypervolumeReference{{1, 1}, {1, 4}, "", std::nullopt}).validate(), "");
}

TEST(Pareto, NonDominatedFilterKeepsTheFirstOfEqualPointsAndDropsNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> values = {1, 5, 2, 3, 3, 4, 4, 1, 2, 3, 5, 5, nan, 0};
  EXPECT_EQ(non_dominated_indices(values, 2), (std::vector<std::size_t>{0, 1, 3}));
  const std::vector<double> three = {1, 2, 3, 2, 1, 3, 2, 2, 2, 3, 3, 3};
  EXPECT_EQ(non_dominated_indices(three, 3), (std::vector<std::size_t>{0, 1, 2}));
}

TEST(Pareto, FastNonDominatedSortRanksFrontByFront) {
  const std::vector<double> values = {1, 5, 2, 3, 3, 4, 4, 1, 2, 3, 5, 5};
  const std::vector<std::vector<std::size_t>> fronts = non_dominated_fronts(values, 2);
  ASSERT_EQ(fronts.size(), 3u);
  EXPECT_EQ(fronts[0], (std::vector<std::size_t>{0, 1, 3, 4}));  // equal points share a front
  EXPECT_EQ(fronts[1], (std::vector<std::size_t>{2}));
  EXPECT_EQ(fronts[2], (std::vector<std::size_t>{5}));
}

// (0, 4), (1, 3), (2, 2), (4, 0): both objectives span 4; (1, 3) has neighbours 2 apart in each,
// (2, 2) neighbours 3 apart in each.
TEST(Pareto, CrowdingDistanceSumsTheNormalisedGaps) {
  const std::vector<double> values = {0, 4, 1, 3, 2, 2, 4, 0};
  const std::vector<std::size_t> front = {0, 1, 2, 3};
  const std::vector<double> d = crowding_distances(values, 2, front);
  EXPECT_TRUE(std::isinf(d[0]));
  EXPECT_DOUBLE_EQ(d[1], 0.5 + 0.5);
  EXPECT_DOUBLE_EQ(d[2], 0.75 + 0.75);
  EXPECT_TRUE(std::isinf(d[3]));
}

// Normalised, the line between the extremes (0, 1) and (1, 0) is f0 + f1 = 1; (0.1, 0.4) lies
// 0.5 / sqrt(2) from it towards the ideal, (0.5, 0.2) 0.3 / sqrt(2).
TEST(Pareto, TheKneeIsFarthestFromTheLineBetweenTheExtremes) {
  const std::vector<double> raw = {0, 10, 1, 4, 5, 2, 10, 0};  // J in [0, 10], effort in [0, 10]
  const HypervolumeReference frame{{0, 0}, {10, 10}, "test", std::nullopt};
  const FrontPoints p = front_points(raw, frame);
  EXPECT_EQ(p.best_first, 0u);
  EXPECT_EQ(p.best_second, 3u);
  EXPECT_EQ(p.knee, 1u);
  // Unnormalised the same here, as both objectives have the same range.
  EXPECT_EQ(front_points(raw, std::nullopt).knee, 1u);
}

TEST(Pareto, WithoutABulgeTheKneeHasTheSmallestNormalisedSum) {
  // A straight front: every sum is 1, so the first; a concave one: its middle lies beyond the line.
  EXPECT_EQ(front_points(std::vector<double>{0, 1, 0.5, 0.5, 1, 0}, std::nullopt).knee, 0u);
  EXPECT_EQ(front_points(std::vector<double>{0, 1, 0.8, 0.8, 1, 0}, std::nullopt).knee, 0u);
  // One or two points.
  EXPECT_EQ(front_points(std::vector<double>{3, 3}, std::nullopt).knee, 0u);
  const FrontPoints two = front_points(std::vector<double>{1, 0.2, 0.1, 1}, std::nullopt);
  EXPECT_EQ(two.best_first, 1u);
  EXPECT_EQ(two.best_second, 0u);
  EXPECT_EQ(two.knee, 1u);  // sums 1.2 and 1.1
}

TEST(ParetoArchive, KeepsTheNonDominatedSetSortedAndItsHypervolume) {
  ParetoArchive archive(2);
  const std::vector<double> x = {0.0};
  EXPECT_TRUE(archive.insert(x, std::vector<double>{0.5, 0.5}, 1));
  EXPECT_FALSE(archive.insert(x, std::vector<double>{0.5, 0.5}, 2));  // equal
  EXPECT_FALSE(archive.insert(x, std::vector<double>{0.6, 0.7}, 3));  // dominated
  EXPECT_TRUE(archive.insert(x, std::vector<double>{0.8, 0.2}, 4));
  EXPECT_TRUE(archive.insert(x, std::vector<double>{0.2, 0.8}, 5));
  EXPECT_TRUE(archive.insert(x, std::vector<double>{0.4, 0.4}, 6));  // evicts (0.5, 0.5)
  ASSERT_EQ(archive.size(), 3u);
  EXPECT_EQ(archive.points()[0].f, (std::vector<double>{0.2, 0.8}));
  EXPECT_EQ(archive.points()[1].f, (std::vector<double>{0.4, 0.4}));
  EXPECT_EQ(archive.points()[1].evaluation, 6u);
  EXPECT_EQ(archive.points()[2].f, (std::vector<double>{0.8, 0.2}));
  const HypervolumeReference frame{{0, 0}, {1, 1}, "test", std::nullopt};
  EXPECT_EQ(archive.hypervolume(frame), hypervolume_2d(archive.values(), kUnit));
  EXPECT_NEAR(archive.hypervolume(frame), 0.16 + 0.6 * 0.4 + 0.2 * 0.2, 1e-15);
}

}  // namespace
}  // namespace quadtune
