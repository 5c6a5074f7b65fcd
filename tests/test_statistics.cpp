#include "reports/statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <set>
#include <stdexcept>
#include <vector>

namespace quadtune::reports {
namespace {

// Type 7 by hand for {1, 2, 3, 4, 10}: h = 4p, so p = 1/4, 1/2, 3/4 land on x[1], x[2], x[3]
// (R: quantile(c(1,2,3,4,10), c(.25,.5,.75)) = 2, 3, 4).
TEST(StatisticsQuantile, OrderStatisticsOfFiveValues) {
  const std::vector<double> values = {10.0, 1.0, 4.0, 2.0, 3.0};
  EXPECT_DOUBLE_EQ(quantile(values, 0.25), 2.0);
  EXPECT_DOUBLE_EQ(quantile(values, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile(values, 0.75), 4.0);
  EXPECT_DOUBLE_EQ(quantile(values, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(values, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(median(values), 3.0);
  EXPECT_DOUBLE_EQ(interquartile_range(values), 2.0);
}

// {1, 2, 3, 4}: h = 3p. p = 0.1: h = 0.3, 1 + 0.3 (2 - 1) = 1.3; p = 1/4: 1.75; p = 3/4: 3.25.
TEST(StatisticsQuantile, InterpolatesBetweenOrderStatistics) {
  const std::vector<double> values = {4.0, 3.0, 2.0, 1.0};
  EXPECT_DOUBLE_EQ(quantile(values, 0.1), 1.3);
  EXPECT_DOUBLE_EQ(quantile(values, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(median(values), 2.5);
  EXPECT_DOUBLE_EQ(interquartile_range(values), 1.5);
  const std::vector<double> single = {7.0};
  EXPECT_DOUBLE_EQ(quantile(single, 0.3), 7.0);
  EXPECT_DOUBLE_EQ(interquartile_range(single), 0.0);
}

TEST(StatisticsQuantile, RejectsEmptySamplesAndProbabilitiesOutsideTheUnitInterval) {
  const std::vector<double> empty;
  const std::vector<double> values = {1.0, 2.0};
  EXPECT_THROW(quantile(empty, 0.5), std::invalid_argument);
  EXPECT_THROW(median(empty), std::invalid_argument);
  EXPECT_THROW(interquartile_range(empty), std::invalid_argument);
  EXPECT_THROW(quantile(values, -0.01), std::invalid_argument);
  EXPECT_THROW(quantile(values, 1.01), std::invalid_argument);
  EXPECT_THROW(quantile(values, std::nan("")), std::invalid_argument);
}

// 10, 10 take ranks 1, 2 (mean 1.5); the three 20s ranks 3, 4, 5 (mean 4); 30 rank 6.
TEST(StatisticsRanks, TiesShareTheMeanOfTheirRanks) {
  const std::vector<double> values = {10.0, 20.0, 10.0, 30.0, 20.0, 20.0};
  EXPECT_EQ(average_ranks(values), (std::vector<double>{1.5, 4.0, 1.5, 6.0, 4.0, 4.0}));
  EXPECT_TRUE(average_ranks(std::vector<double>{}).empty());
}

// Table values: Phi(1.96) = 0.9750021048517795, z_0.95 = 1.6448536269514722.
TEST(StatisticsDistributions, NormalSurvivalMatchesTables) {
  EXPECT_NEAR(normal_survival(1.96), 0.024997895148220435, 1e-15);
  EXPECT_NEAR(normal_survival(-1.96), 0.975002104851780, 1e-14);
  EXPECT_NEAR(normal_survival(1.6448536269514722), 0.05, 1e-15);
  EXPECT_DOUBLE_EQ(normal_survival(0.0), 0.5);
}

// Quantiles of the chi-square tables: 0.95 for 1, 2, 10 and 100 degrees of freedom, 0.99 and 0.05
// for 10. dof 10 at 3.94 takes the series branch (x/2 < dof/2 + 1), the others the fraction.
TEST(StatisticsDistributions, ChiSquareSurvivalMatchesTables) {
  EXPECT_NEAR(chi_square_survival(3.841458820694124, 1.0), 0.05, 1e-9);
  EXPECT_NEAR(chi_square_survival(5.991464547107979, 2.0), 0.05, 1e-9);
  EXPECT_NEAR(chi_square_survival(18.307038053275146, 10.0), 0.05, 1e-9);
  EXPECT_NEAR(chi_square_survival(23.209251158954356, 10.0), 0.01, 1e-9);
  EXPECT_NEAR(chi_square_survival(3.940299136119, 10.0), 0.95, 1e-9);
  EXPECT_NEAR(chi_square_survival(124.34211340400407, 100.0), 0.05, 1e-8);
  EXPECT_DOUBLE_EQ(chi_square_survival(0.0, 3.0), 1.0);
  EXPECT_DOUBLE_EQ(chi_square_survival(std::numeric_limits<double>::infinity(), 3.0), 0.0);
}

// Closed forms: dof 2, e^(-x/2); dof 4, e^(-x/2) (1 + x/2); dof 1, 2 P(Z > sqrt x);
// dof 3, 2 P(Z > sqrt x) + sqrt(2 x / pi) e^(-x/2). Both sides of the series/fraction switch.
TEST(StatisticsDistributions, ChiSquareSurvivalMatchesClosedForms) {
  for (double x : {0.1, 0.9, 1.5, 2.9, 3.1, 7.0, 20.0, 60.0}) {
    SCOPED_TRACE(x);
    const double two_tails = 2.0 * normal_survival(std::sqrt(x));
    EXPECT_NEAR(chi_square_survival(x, 2.0) / std::exp(-x / 2.0), 1.0, 1e-12);
    EXPECT_NEAR(chi_square_survival(x, 4.0) / (std::exp(-x / 2.0) * (1.0 + x / 2.0)), 1.0, 1e-12);
    EXPECT_NEAR(chi_square_survival(x, 1.0) / two_tails, 1.0, 1e-10);
    const double dof3 = two_tails + std::sqrt(2.0 * x / std::numbers::pi) * std::exp(-x / 2.0);
    EXPECT_NEAR(chi_square_survival(x, 3.0) / dof3, 1.0, 1e-10);
  }
}

TEST(StatisticsDistributions, ChiSquareRejectsNonPositiveDegreesOfFreedom) {
  EXPECT_THROW(chi_square_survival(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(chi_square_survival(1.0, -2.0), std::invalid_argument);
  EXPECT_THROW(chi_square_survival(std::nan(""), 2.0), std::invalid_argument);
}

// The null distribution of U by brute force: every way of giving m of the values 0..m+n-1 to the
// first sample, by bit mask. Returns the two-sided p-value 2 min(P(U <= u), P(U >= u)), at most 1.
double enumerated_rank_sum_p_value(int m, int n, double u) {
  double at_most = 0.0, at_least = 0.0, total = 0.0;
  for (unsigned mask = 0; mask < (1u << (m + n)); ++mask) {
    if (std::popcount(mask) != m) continue;
    double split_u = 0.0;
    int second_below = 0;
    for (int v = 0; v < m + n; ++v) {
      if (mask & (1u << v))
        split_u += second_below;
      else
        ++second_below;
    }
    total += 1.0;
    at_most += split_u <= u ? 1.0 : 0.0;
    at_least += split_u >= u ? 1.0 : 0.0;
  }
  return std::min(1.0, 2.0 * std::min(at_most, at_least) / total);
}

// first, first + 1, ..., count values.
std::vector<double> consecutive(std::size_t count, double first) {
  std::vector<double> values(count);
  std::iota(values.begin(), values.end(), first);
  return values;
}

// {1,2,3} against {4,5,6}: U = 0, and of the C(6,3) = 20 equally likely splits one gives U = 0
// and one U = 9, so p = 2 / 20.
TEST(StatisticsRankSum, ExactSmallCaseByHand) {
  const std::vector<double> low = {1.0, 2.0, 3.0};
  const std::vector<double> high = {4.0, 5.0, 6.0};
  const RankSumResult below = rank_sum_test(low, high);
  EXPECT_TRUE(below.exact);
  EXPECT_DOUBLE_EQ(below.u, 0.0);
  EXPECT_DOUBLE_EQ(below.p_value, 0.1);
  EXPECT_EQ(below.direction, -1);
  const RankSumResult above = rank_sum_test(high, low);
  EXPECT_DOUBLE_EQ(above.u, 9.0);
  EXPECT_DOUBLE_EQ(above.p_value, 0.1);
  EXPECT_EQ(above.direction, 1);
  // One value each: U is 0 or 1 with probability 1/2, so p = min(1, 2 * 1/2) = 1.
  const RankSumResult single = rank_sum_test(std::vector<double>{1.0}, std::vector<double>{2.0});
  EXPECT_DOUBLE_EQ(single.p_value, 1.0);
}

// Every U the sample sizes allow, the dynamic programme against the enumeration above.
TEST(StatisticsRankSum, ExactPValuesMatchBruteForceEnumeration) {
  for (auto [m, n] : {std::pair{1, 1}, {2, 3}, {3, 2}, {4, 4}, {5, 7}, {7, 8}, {1, 9}}) {
    std::set<double> seen;
    for (unsigned mask = 0; mask < (1u << (m + n)); ++mask) {
      if (std::popcount(mask) != m) continue;
      std::vector<double> a, b;
      for (int v = 0; v < m + n; ++v) (mask & (1u << v) ? a : b).push_back(v);
      const RankSumResult result = rank_sum_test(a, b);
      if (!seen.insert(result.u).second) continue;
      SCOPED_TRACE(testing::Message() << m << " x " << n << ", U = " << result.u);
      EXPECT_TRUE(result.exact);
      EXPECT_NEAR(result.p_value, enumerated_rank_sum_p_value(m, n, result.u), 1e-12);
    }
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(m * n + 1));
  }
}

// R ?wilcox.test, x <- c(0.80, ...), y <- c(1.15, ...): W = 35 and, with alternative "greater",
// p = 0.1272, so two-sided 0.2544; by enumeration of the C(15,10) splits 2 * 382 / 3003.
TEST(StatisticsRankSum, ExactPValueOfTheRDocumentationExample) {
  const std::vector<double> x = {0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
  const std::vector<double> y = {1.15, 0.88, 0.90, 0.74, 1.21};
  const RankSumResult result = rank_sum_test(x, y);
  EXPECT_TRUE(result.exact);
  EXPECT_DOUBLE_EQ(result.u, 35.0);
  EXPECT_NEAR(result.p_value, 2.0 * 382.0 / 3003.0, 1e-12);
  EXPECT_NEAR(result.p_value, 0.2544, 5e-5);
  EXPECT_EQ(result.direction, 1);
}

// Both at 50 the test stays exact: U = 0 is one split of C(100, 50), p = 2 / C(100, 50). At 3 and
// 50, p = 2 / C(53, 3) = 2 / 23426. At 51 it switches to the normal approximation.
TEST(StatisticsRankSum, ExactUpToFiftyValuesPerSample) {
  const std::vector<double> low = consecutive(50, 0.0);
  std::vector<double> high = consecutive(50, 50.0);
  const RankSumResult largest = rank_sum_test(low, high);
  EXPECT_TRUE(largest.exact);
  EXPECT_NEAR(largest.p_value / (2.0 / 1.00891344545564193e29), 1.0, 1e-9);
  const RankSumResult unequal = rank_sum_test(std::vector<double>{-3.0, -2.0, -1.0}, high);
  EXPECT_TRUE(unequal.exact);
  EXPECT_NEAR(unequal.p_value, 2.0 / 23426.0, 1e-15);
  high.push_back(100.0);
  EXPECT_FALSE(rank_sum_test(low, high).exact);
}

// a = 1..60, b = 30.5..89.5: a_i beats the b_j with j <= i - 30, so U = 1 + ... + 30 = 465.
// U - m n / 2 = -1335, continuity-corrected -1334.5; sigma^2 = 60 * 60 / 12 * 121 = 36300 (no
// ties); z = -1334.5 / sqrt(36300) = -7.004308; p = 2 Phi(z) = 2.4820867e-12.
TEST(StatisticsRankSum, NormalApproximationForLargeSamples) {
  const RankSumResult result = rank_sum_test(consecutive(60, 1.0), consecutive(60, 30.5));
  EXPECT_FALSE(result.exact);
  EXPECT_DOUBLE_EQ(result.u, 465.0);
  EXPECT_NEAR(result.p_value / 2.4820867057985253e-12, 1.0, 1e-6);
  EXPECT_EQ(result.direction, -1);
}

// a = {1, 2, 2}, b = {2, 3, 3}: pooled ranks 1, 3, 3, 3, 5.5, 5.5, so R_a = 7 and U = 7 - 6 = 1
// (the two 2s of a tie the 2 of b: 1/2 each). U - 9/2 = -3.5, corrected -3. Tie groups of 3 and 2:
// sum(t^3 - t) = 24 + 6 = 30, sigma^2 = 9/12 (7 - 30 / 30) = 4.5, z = -3 / sqrt(4.5) = -sqrt 2,
// p = 2 Phi(-sqrt 2) = erfc(1).
TEST(StatisticsRankSum, NormalApproximationWithTiesByHand) {
  const RankSumResult result =
      rank_sum_test(std::vector<double>{1.0, 2.0, 2.0}, std::vector<double>{2.0, 3.0, 3.0});
  EXPECT_FALSE(result.exact);
  EXPECT_DOUBLE_EQ(result.u, 1.0);
  EXPECT_NEAR(result.p_value, std::erfc(1.0), 1e-14);
  EXPECT_EQ(result.direction, -1);
}

// R ?wilcox.test depression data, unpaired: wilcox.test(x, y) gives W = 58, p-value = 0.1329. y
// has ties (1.06 and 1.29 twice), so R uses the normal approximation: U - 81/2 = 17.5, corrected
// 17; sigma^2 = 81/12 (19 - 12 / (18 * 17)) = 127.98529; z = 1.5026882, p = 0.1329195.
TEST(StatisticsRankSum, NormalApproximationOfTheDepressionExample) {
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  const RankSumResult result = rank_sum_test(x, y);
  EXPECT_FALSE(result.exact);
  EXPECT_DOUBLE_EQ(result.u, 58.0);
  EXPECT_NEAR(result.p_value, 0.13291945818531886, 1e-12);
  EXPECT_NEAR(result.p_value, 0.1329, 5e-5);
  EXPECT_EQ(result.direction, 1);
}

TEST(StatisticsRankSum, AllValuesEqualAndEmptySamples) {
  const std::vector<double> same = {1.0, 1.0};
  const RankSumResult result = rank_sum_test(same, same);
  EXPECT_DOUBLE_EQ(result.u, 2.0);
  EXPECT_DOUBLE_EQ(result.p_value, 1.0);
  EXPECT_EQ(result.direction, 0);
  EXPECT_THROW(rank_sum_test(std::vector<double>{}, same), std::invalid_argument);
  EXPECT_THROW(rank_sum_test(same, std::vector<double>{}), std::invalid_argument);
}

// Sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1: 0.02, 0.03, 0.06, 0.04, the last raised to 0.06
// by the running maximum.
TEST(StatisticsHolm, StepDownAdjustmentInTheGivenOrder) {
  const std::vector<double> adjusted = holm_adjust(std::vector<double>{0.01, 0.04, 0.03, 0.005});
  const std::vector<double> expected = {0.03, 0.06, 0.06, 0.02};
  ASSERT_EQ(adjusted.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(adjusted[i], expected[i], 1e-15);
}

// {0.7, 0.8}: 2 * 0.7 = 1.4 capped at 1, and 0.8 raised to 1. {0.6, 0.2}: 0.4, then 0.6.
TEST(StatisticsHolm, CappedAtOneAndMonotone) {
  EXPECT_EQ(holm_adjust(std::vector<double>{0.7, 0.8}), (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(holm_adjust(std::vector<double>{0.6, 0.2}), (std::vector<double>{0.6, 0.4}));
  EXPECT_EQ(holm_adjust(std::vector<double>{0.01, 0.01}), (std::vector<double>{0.02, 0.02}));
  EXPECT_TRUE(holm_adjust(std::vector<double>{}).empty());
  EXPECT_THROW(holm_adjust(std::vector<double>{0.5, 1.5}), std::invalid_argument);
  EXPECT_THROW(holm_adjust(std::vector<double>{-0.1}), std::invalid_argument);
}

// R ?friedman.test, RoundingTimes (Hollander & Wolfe): Friedman chi-squared = 11.143, df = 2,
// p-value = 0.003805. Blocks 7, 15, 17 and 22 hold ties. By hand: rank sums 53, 47, 32 over 22
// blocks; 12 * 126 / (264 - 36 / 2) = 78 / 7.
TEST(StatisticsFriedman, RoundingTimesExample) {
  const std::vector<std::vector<double>> rounding_times = {
      {5.40, 5.50, 5.55}, {5.85, 5.70, 5.75}, {5.20, 5.60, 5.50}, {5.55, 5.50, 5.40},
      {5.90, 5.85, 5.70}, {5.45, 5.55, 5.60}, {5.40, 5.40, 5.35}, {5.45, 5.50, 5.35},
      {5.25, 5.15, 5.00}, {5.85, 5.80, 5.70}, {5.25, 5.20, 5.10}, {5.65, 5.55, 5.45},
      {5.60, 5.35, 5.45}, {5.05, 5.00, 4.95}, {5.50, 5.50, 5.40}, {5.45, 5.55, 5.50},
      {5.55, 5.55, 5.35}, {5.45, 5.50, 5.55}, {5.50, 5.45, 5.25}, {5.65, 5.60, 5.40},
      {5.70, 5.65, 5.55}, {6.30, 6.30, 6.25}};
  const FriedmanResult result = friedman_test(rounding_times);
  EXPECT_EQ(result.blocks, 22u);
  EXPECT_NEAR(result.statistic, 78.0 / 7.0, 1e-12);
  EXPECT_NEAR(result.statistic, 11.143, 5e-4);
  EXPECT_NEAR(result.p_value, 0.003805, 5e-7);
  ASSERT_EQ(result.mean_ranks.size(), 3u);
  EXPECT_NEAR(result.mean_ranks[0], 53.0 / 22.0, 1e-12);
  EXPECT_NEAR(result.mean_ranks[1], 47.0 / 22.0, 1e-12);
  EXPECT_NEAR(result.mean_ranks[2], 32.0 / 22.0, 1e-12);
}

// Four blocks ranked 1, 2, 3 alike: rank sums 4, 8, 12, statistic 12 (4 + 0 + 16) / (4 * 3 * 4) = 8
// and, at 2 degrees of freedom, p = e^(-8/2).
TEST(StatisticsFriedman, ConsistentOrderWithoutTies) {
  const std::vector<std::vector<double>> blocks = {
      {1.0, 2.0, 3.0}, {10.0, 20.0, 30.0}, {0.1, 0.5, 0.9}, {-3.0, -2.0, 7.0}};
  const FriedmanResult result = friedman_test(blocks);
  EXPECT_DOUBLE_EQ(result.statistic, 8.0);
  EXPECT_NEAR(result.p_value, std::exp(-4.0), 1e-14);
  EXPECT_EQ(result.mean_ranks, (std::vector<double>{1.0, 2.0, 3.0}));
}

// {1, 1, 2} ranks 1.5, 1.5, 3 (one tie of 2: t^3 - t = 6); {1, 2, 3} ranks 1, 2, 3. Rank sums
// 2.5, 3.5, 6 against n (k + 1) / 2 = 4: 12 (2.25 + 0.25 + 4) / (2 * 3 * 4 - 6 / 2) = 78 / 21;
// p = e^(-39/21). Without the tie correction it would be 78 / 24.
TEST(StatisticsFriedman, TieCorrectionByHand) {
  const FriedmanResult result = friedman_test({{1.0, 1.0, 2.0}, {1.0, 2.0, 3.0}});
  EXPECT_NEAR(result.statistic, 78.0 / 21.0, 1e-12);
  EXPECT_NEAR(result.p_value, std::exp(-39.0 / 21.0), 1e-12);
  EXPECT_EQ(result.mean_ranks, (std::vector<double>{1.25, 1.75, 3.0}));
}

// One block {3, 1, 2}: 12 (1 + 1 + 0) / (1 * 3 * 4) = 2, but the p-value is 1 by contract.
// Every block tied throughout: 0 / 0, reported as statistic 0 and p-value 1.
TEST(StatisticsFriedman, SingleBlockAndAllTied) {
  const FriedmanResult single = friedman_test({{3.0, 1.0, 2.0}});
  EXPECT_DOUBLE_EQ(single.statistic, 2.0);
  EXPECT_DOUBLE_EQ(single.p_value, 1.0);
  const FriedmanResult tied = friedman_test({{4.0, 4.0}, {1.0, 1.0}});
  EXPECT_DOUBLE_EQ(tied.statistic, 0.0);
  EXPECT_DOUBLE_EQ(tied.p_value, 1.0);
}

TEST(StatisticsFriedman, RejectsBadShapes) {
  EXPECT_THROW(friedman_test({}), std::invalid_argument);
  EXPECT_THROW(friedman_test({{1.0}, {2.0}}), std::invalid_argument);
  EXPECT_THROW(friedman_test({{1.0, 2.0, 3.0}, {1.0, 2.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace quadtune::reports
