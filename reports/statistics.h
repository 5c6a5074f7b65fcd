#pragma once

// Descriptive statistics and the hypothesis tests of the report (docs/reports.md): quantiles,
// the two-sided Mann-Whitney rank-sum test, Holm's step-down correction and Friedman's test.
// Depends on nothing but the standard library.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace quadtune::reports {

// The p-quantile, 0 <= p <= 1, by linear interpolation between order statistics (Hyndman & Fan
// type 7, R's default). Throws std::invalid_argument on an empty sample or p outside [0, 1].
double quantile(std::span<const double> values, double p);
double median(std::span<const double> values);
// Q3 - Q1 under the same definition.
double interquartile_range(std::span<const double> values);
double mean(std::span<const double> values);

// The ranks 1..n of values, ties given the mean of the ranks they span (ascending: the smallest
// value has rank 1).
std::vector<double> average_ranks(std::span<const double> values);

// Upper tail of the standard normal, P(Z > z).
double normal_survival(double z);
// Upper tail of the chi-square distribution with dof degrees of freedom, P(X > x).
double chi_square_survival(double x, double dof);

// Samples of at most this many values each get the exact null distribution.
inline constexpr std::size_t kExactRankSumLimit = 50;

struct RankSumResult {
  double u = 0.0;        // U of sample a: the number of pairs (a_i, b_j) with a_i > b_j, ties 1/2
  double p_value = 1.0;  // two-sided
  bool exact = false;    // exact null distribution (small samples) or normal approximation
  // The Hodges-Lehmann-free direction: -1 when a tends to be smaller than b (U < n_a n_b / 2),
  // +1 when larger, 0 when U is exactly in the middle.
  int direction = 0;
};

// The two-sided Wilcoxon-Mann-Whitney rank-sum test of a against b. Exact when both samples have at
// most kExactRankSumLimit values: without ties the null distribution of U, with ties the
// permutation distribution of the rank sum given the pooled midranks (as coin's exact
// wilcox_test; R's wilcox.test would fall back to the normal approximation, whose p can go below
// what any split of so few values allows). Larger samples: the normal approximation with the tie
// correction of the variance and a continuity correction of 1/2, as R's wilcox.test. Throws
// std::invalid_argument when either sample is empty.
RankSumResult rank_sum_test(std::span<const double> a, std::span<const double> b);

// The smallest two-sided p that rank_sum_test can give samples of m and n values: 2 / C(m + n, m)
// in the exact regime (one split of all of them), 0 beyond it (the approximation has no floor).
double smallest_rank_sum_p(std::size_t m, std::size_t n);

// A percentile bootstrap interval of `statistic` over resamples of `values` (with replacement),
// drawn from a fixed seed so that the report is the same on every run.
struct Interval {
  double low = 0.0, high = 0.0;
};
Interval bootstrap_interval(std::span<const double> values,
                            const std::function<double(std::span<const double>)>& statistic,
                            double level = 0.95, std::size_t resamples = 2000,
                            std::uint64_t seed = 20240611);

// Holm's step-down adjusted p-values, in the order given: monotone, each at most 1.
std::vector<double> holm_adjust(std::span<const double> p_values);

struct FriedmanResult {
  std::vector<double> mean_ranks;  // per treatment, rank 1 the smallest value within a block
  double statistic = 0.0;          // chi-square statistic, tie-corrected
  double p_value = 1.0;            // against chi-square with treatments - 1 degrees of freedom
  std::size_t blocks = 0;
};

// Friedman's test: blocks[b][t] is the value of treatment t in block b (lower is better). Needs
// at least two treatments and one block, every block the same length; throws
// std::invalid_argument otherwise. With a single block the p-value is 1.
FriedmanResult friedman_test(const std::vector<std::vector<double>>& blocks);

}  // namespace quadtune::reports
