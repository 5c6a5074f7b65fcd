#include "quadtune/reports/statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <set>
#include <span>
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

// The permutation distribution of the rank sum with ties by brute force: every way of giving
// a.size() of the pooled values to the first sample, each split's rank sum from the pooled
// midranks. Returns 2 min(P(S <= s), P(S >= s)), at most 1.
double enumerated_tied_p_value(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> pooled = a;
  pooled.insert(pooled.end(), b.begin(), b.end());
  const std::vector<double> ranks = average_ranks(pooled);
  const int n = static_cast<int>(pooled.size()), m = static_cast<int>(a.size());
  const double observed = std::accumulate(ranks.begin(), ranks.begin() + m, 0.0);
  double total = 0.0, at_most = 0.0, at_least = 0.0;
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    if (std::popcount(mask) != m) continue;
    double sum = 0.0;
    for (int v = 0; v < n; ++v)
      if (mask & (1u << v)) sum += ranks[static_cast<std::size_t>(v)];
    total += 1.0;
    at_most += sum <= observed + 1e-9 ? 1.0 : 0.0;
    at_least += sum >= observed - 1e-9 ? 1.0 : 0.0;
  }
  return std::min(1.0, 2.0 * std::min(at_most, at_least) / total);
}

// a = {1, 2, 2}, b = {2, 3, 3}: pooled midranks 1, 3, 3, 3, 5.5, 5.5, so a's rank sum is 7 and
// U = 7 - 6 = 1. Of the C(6, 3) = 20 splits, the 3 that take the 1 and two of the 3s sum to 7 and
// none to less, every one to at least 7: p = 2 * 3 / 20 = 0.3 (exact, where R's normal
// approximation would give erfc(1) = 0.157).
TEST(StatisticsRankSum, ExactWithTiesByHand) {
  const RankSumResult result =
      rank_sum_test(std::vector<double>{1.0, 2.0, 2.0}, std::vector<double>{2.0, 3.0, 3.0});
  EXPECT_TRUE(result.exact);
  EXPECT_DOUBLE_EQ(result.u, 1.0);
  EXPECT_NEAR(result.p_value, 0.3, 1e-14);
  EXPECT_EQ(result.direction, -1);
}

// Three seeds that all fail (rate 1) against three that never do: the exact p is the floor
// 2 / C(6, 3) = 0.1, never the 0.047 of the normal approximation, so three seeds cannot reach
// 0.05 however the values tie.
TEST(StatisticsRankSum, TiedSamplesCannotGoBelowTheExactFloor) {
  const RankSumResult result =
      rank_sum_test(std::vector<double>{0.0, 0.0, 0.0}, std::vector<double>{1.0, 1.0, 1.0});
  EXPECT_TRUE(result.exact);
  EXPECT_NEAR(result.p_value, 0.1, 1e-14);
  EXPECT_DOUBLE_EQ(smallest_rank_sum_p(3, 3), 0.1);
  EXPECT_NEAR(smallest_rank_sum_p(10, 10), 2.0 / 184756.0, 1e-18);
  EXPECT_NEAR(smallest_rank_sum_p(2, 5), 2.0 / 21.0, 1e-15);
  EXPECT_DOUBLE_EQ(smallest_rank_sum_p(51, 3), 0.0);  // the approximation has no floor
  EXPECT_DOUBLE_EQ(smallest_rank_sum_p(0, 3), 1.0);
}

// Samples with ties drawn at random from few values: the dynamic programme against the
// enumeration of every split.
TEST(StatisticsRankSum, ExactTiedPValuesMatchBruteForceEnumeration) {
  std::uint64_t state = 12345;
  const auto draw = [&state](int levels) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>((state >> 33) % static_cast<std::uint64_t>(levels));
  };
  for (auto [m, n] : {std::pair{2, 3}, {3, 3}, {4, 5}, {5, 5}, {6, 7}, {3, 9}}) {
    for (int trial = 0; trial < 6; ++trial) {
      std::vector<double> a, b;
      for (int i = 0; i < m; ++i) a.push_back(draw(4));
      for (int i = 0; i < n; ++i) b.push_back(draw(4) + (trial % 2));
      SCOPED_TRACE(testing::Message() << m << " x " << n << ", trial " << trial);
      const RankSumResult result = rank_sum_test(a, b);
      EXPECT_TRUE(result.exact);
      EXPECT_NEAR(result.p_value, enumerated_tied_p_value(a, b), 1e-12);
    }
  }
}

// Past 50 values a sample, the normal approximation with R's tie correction: a = 30 ones and 30
// twos, b = 30 twos and 30 threes. Midranks 15.5, 60.5 and 105.5, so R_a = 2280 and
// U = 2280 - 1830 = 450; U - 1800 = -1350, corrected -1349.5; ties 2 (30^3 - 30) + (60^3 - 60)
// = 269880; sigma^2 = 3600 / 12 (121 - 269880 / (120 * 119)).
TEST(StatisticsRankSum, NormalApproximationWithTiesForLargeSamples) {
  std::vector<double> a(30, 1.0), b(30, 2.0);
  a.insert(a.end(), 30, 2.0);
  b.insert(b.end(), 30, 3.0);
  const RankSumResult result = rank_sum_test(a, b);
  EXPECT_FALSE(result.exact);
  EXPECT_DOUBLE_EQ(result.u, 450.0);
  const double sigma = std::sqrt(300.0 * (121.0 - 269880.0 / (120.0 * 119.0)));
  EXPECT_NEAR(result.p_value, std::erfc(1349.5 / sigma / std::sqrt(2.0)), 1e-14);
  EXPECT_EQ(result.direction, -1);
}

// R ?wilcox.test depression data, unpaired: W = 58. y has ties (1.06 and 1.29 twice), where R
// falls back to the normal approximation (p = 0.1329); here the exact permutation p over the
// C(18, 9) = 48620 splits, by enumeration.
TEST(StatisticsRankSum, ExactPValueOfTheDepressionExampleWithItsTies) {
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  const RankSumResult result = rank_sum_test(x, y);
  EXPECT_TRUE(result.exact);
  EXPECT_DOUBLE_EQ(result.u, 58.0);
  EXPECT_NEAR(result.p_value, enumerated_tied_p_value(x, y), 1e-12);
  EXPECT_NEAR(result.p_value, 0.1329, 0.02);  // close to R's approximation
  EXPECT_EQ(result.direction, 1);
}

// The bootstrap interval is the same on every run (a fixed seed), lies within the sample's range
// and holds the statistic; a constant sample has a point interval.
TEST(StatisticsBootstrap, IsDeterministicAndBracketsTheStatistic) {
  const std::vector<double> v = {0.0, 0.03, 0.03, 0.1, 0.2, 0.0, 0.5, 0.07, 0.0, 0.12};
  const auto med = [](std::span<const double> s) { return median(s); };
  const Interval a = bootstrap_interval(v, med);
  const Interval b = bootstrap_interval(v, med);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_LE(a.low, median(v));
  EXPECT_GE(a.high, median(v));
  EXPECT_GE(a.low, 0.0);
  EXPECT_LE(a.high, 0.5);
  EXPECT_LT(a.low, a.high);
  // A wider level gives a wider interval; another seed another one, still around the median.
  const Interval wide = bootstrap_interval(v, med, 0.99);
  EXPECT_LE(wide.low, a.low);
  EXPECT_GE(wide.high, a.high);
  const std::vector<double> constant(5, 0.25);
  const Interval point = bootstrap_interval(constant, med);
  EXPECT_EQ(point.low, 0.25);
  EXPECT_EQ(point.high, 0.25);
  EXPECT_THROW(bootstrap_interval(std::vector<double>{}, med), std::invalid_argument);
  EXPECT_THROW(bootstrap_interval(v, med, 1.0), std::invalid_argument);
  EXPECT_DOUBLE_EQ(mean(v), 1.05 / 10.0);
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
