#include "quadtune/reports/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace quadtune::reports {
namespace {

std::vector<double> sorted_copy(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("statistics: empty sample");
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

// Hyndman & Fan type 7: h = (n - 1) p, x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]).
double quantile_of_sorted(const std::vector<double>& sorted, double p) {
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("quantile: p outside [0, 1]");
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lower = static_cast<std::size_t>(std::floor(h));
  if (lower + 1 >= sorted.size()) return sorted.back();
  return sorted[lower] + (h - static_cast<double>(lower)) * (sorted[lower + 1] - sorted[lower]);
}

// The sizes t of the groups of equal values, for the tie corrections sum(t^3 - t).
double tie_correction(std::span<const double> values) {
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  double sum = 0.0;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i + 1;
    while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
    const auto t = static_cast<double>(j - i);
    sum += t * t * t - t;
    i = j;
  }
  return sum;
}

// Regularized lower incomplete gamma P(a, x) by its series, for x < a + 1 (Numerical Recipes
// 6.2.5): P = e^-x x^a / Gamma(a + 1) * sum_n x^n / ((a + 1) ... (a + n)).
double lower_gamma_series(double a, double x) {
  double term = 1.0 / a;
  double sum = term;
  for (int n = 1; n < 1000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * 1e-16) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Regularized upper incomplete gamma Q(a, x) by its continued fraction, for x >= a + 1, evaluated
// with the modified Lentz method (Numerical Recipes 6.2.7).
double upper_gamma_continued_fraction(double a, double x) {
  constexpr double tiny = 1e-300;
  double b = x + 1.0 - a;
  double c = 1.0 / tiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return h * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

double upper_regularized_gamma(double a, double x) {
  if (x <= 0.0) return 1.0;
  if (x < a + 1.0) return 1.0 - lower_gamma_series(a, x);
  return upper_gamma_continued_fraction(a, x);
}

// counts[u] = the number of ways to choose which m of the m + n distinct values belong to the
// first sample so that its U is u. The values are taken in ascending order; one assigned to the
// first sample after i of the second beats those i.
std::vector<double> rank_sum_null_counts(std::size_t m, std::size_t n) {
  const std::size_t max_u = m * n;
  // ways[j][u] over the values seen so far, j of them in the first sample.
  std::vector<std::vector<double>> ways(m + 1, std::vector<double>(max_u + 1, 0.0));
  ways[0][0] = 1.0;
  for (std::size_t seen = 0; seen < m + n; ++seen) {
    for (std::size_t j = std::min(seen, m - 1) + 1; j-- > 0;) {
      if (seen - j > n) continue;  // more of the second sample than it has
      const std::size_t beaten = seen - j;
      for (std::size_t u = max_u + 1; u-- > beaten;) ways[j + 1][u] += ways[j][u - beaten];
    }
  }
  return ways[m];
}

double exact_rank_sum_p_value(double u, std::size_t m, std::size_t n) {
  const std::vector<double> counts = rank_sum_null_counts(m, n);
  const auto observed = static_cast<std::size_t>(std::llround(u));
  double total = 0.0;
  double at_most = 0.0;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    total += counts[k];
    if (k <= observed) at_most += counts[k];
  }
  const double at_least = total - at_most + counts[observed];
  return std::min(1.0, 2.0 * std::min(at_most, at_least) / total);
}

// The exact two-sided p of a rank sum under ties (the permutation distribution given the pooled
// midranks, as coin's exact wilcox_test): midranks are multiples of 1/2, so with s_i = 2 r_i
// integers, ways[j][t] counts the subsets of j values with sum t. p = 2 min(P(S <= s), P(S >= s)).
double exact_tied_rank_sum_p_value(const std::vector<double>& pooled_ranks, std::size_t m) {
  std::vector<std::size_t> doubled;
  std::size_t top = 0;  // the largest sum of m doubled ranks
  for (double r : pooled_ranks) doubled.push_back(static_cast<std::size_t>(std::llround(2.0 * r)));
  std::vector<std::size_t> sorted = doubled;
  std::sort(sorted.rbegin(), sorted.rend());
  for (std::size_t i = 0; i < m; ++i) top += sorted[i];
  std::vector<std::vector<double>> ways(m + 1, std::vector<double>(top + 1, 0.0));
  ways[0][0] = 1.0;
  for (std::size_t seen = 0; seen < doubled.size(); ++seen) {
    const std::size_t s = doubled[seen];
    for (std::size_t j = std::min(seen, m - 1) + 1; j-- > 0;)
      for (std::size_t t = top + 1; t-- > s;) ways[j + 1][t] += ways[j][t - s];
  }
  std::size_t observed = 0;
  for (std::size_t i = 0; i < m; ++i) observed += doubled[i];
  double total = 0.0, at_most = 0.0, at_least = 0.0;
  for (std::size_t t = 0; t <= top; ++t) {
    total += ways[m][t];
    if (t <= observed) at_most += ways[m][t];
    if (t >= observed) at_least += ways[m][t];
  }
  return std::min(1.0, 2.0 * std::min(at_most, at_least) / total);
}

// splitmix64 (Steele, Lea & Flood 2014): the bootstrap's generator, the same on every platform.
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

double quantile(std::span<const double> values, double p) {
  return quantile_of_sorted(sorted_copy(values), p);
}

double median(std::span<const double> values) {
  return quantile(values, 0.5);
}

double interquartile_range(std::span<const double> values) {
  const std::vector<double> sorted = sorted_copy(values);
  return quantile_of_sorted(sorted, 0.75) - quantile_of_sorted(sorted, 0.25);
}

std::vector<double> average_ranks(std::span<const double> values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t l, std::size_t r) { return values[l] < values[r]; });
  std::vector<double> ranks(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && values[order[j]] == values[order[i]]) ++j;
    // Positions i..j-1 hold ranks i+1..j; each gets their mean.
    const double mean_rank = static_cast<double>(i + 1 + j) / 2.0;
    for (std::size_t k = i; k < j; ++k) ranks[order[k]] = mean_rank;
    i = j;
  }
  return ranks;
}

double normal_survival(double z) {
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

// P(X > x) = Q(dof / 2, x / 2) for X ~ chi-square(dof).
double chi_square_survival(double x, double dof) {
  if (!(dof > 0.0)) throw std::invalid_argument("chi_square_survival: dof must be positive");
  if (std::isnan(x)) throw std::invalid_argument("chi_square_survival: x is NaN");
  if (x == std::numeric_limits<double>::infinity()) return 0.0;
  return upper_regularized_gamma(dof / 2.0, x / 2.0);
}

RankSumResult rank_sum_test(std::span<const double> a, std::span<const double> b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("rank_sum_test: empty sample");
  std::vector<double> pooled(a.begin(), a.end());
  pooled.insert(pooled.end(), b.begin(), b.end());
  const std::vector<double> ranks = average_ranks(pooled);
  const auto m = static_cast<double>(a.size());
  const auto n = static_cast<double>(b.size());

  RankSumResult result;
  // U = R_a - m (m + 1) / 2, R_a the rank sum of a in the pooled sample.
  result.u = std::accumulate(ranks.begin(), ranks.begin() + a.size(), 0.0) - m * (m + 1.0) / 2.0;
  const double centred = result.u - m * n / 2.0;
  result.direction = centred < 0.0 ? -1 : (centred > 0.0 ? 1 : 0);

  const double ties = tie_correction(pooled);
  result.exact = a.size() <= kExactRankSumLimit && b.size() <= kExactRankSumLimit;
  if (result.exact) {
    result.p_value = ties == 0.0 ? exact_rank_sum_p_value(result.u, a.size(), b.size())
                                 : exact_tied_rank_sum_p_value(ranks, a.size());
    return result;
  }
  // R's wilcox.test: sigma^2 = m n / 12 ((N + 1) - sum(t^3 - t) / (N (N - 1))), N = m + n,
  // z = (U - m n / 2 - sign * 1/2) / sigma, p = 2 min(Phi(z), 1 - Phi(z)).
  const double total = m + n;
  const double variance = m * n / 12.0 * ((total + 1.0) - ties / (total * (total - 1.0)));
  if (variance <= 0.0) {
    result.p_value = 1.0;  // every value equal: no evidence either way
    return result;
  }
  const double z = (centred - 0.5 * result.direction) / std::sqrt(variance);
  result.p_value = std::min(1.0, 2.0 * normal_survival(std::abs(z)));
  return result;
}

double smallest_rank_sum_p(std::size_t m, std::size_t n) {
  if (m == 0 || n == 0) return 1.0;
  if (m > kExactRankSumLimit || n > kExactRankSumLimit) return 0.0;
  // 2 / C(m + n, m), the product exact while it stays below 2^53 (C(100, 50) is about 1e29).
  double choose = 1.0;
  for (std::size_t i = 1; i <= std::min(m, n); ++i)
    choose = choose * static_cast<double>(std::max(m, n) + i) / static_cast<double>(i);
  return std::min(1.0, 2.0 / choose);
}

Interval bootstrap_interval(std::span<const double> values,
                            const std::function<double(std::span<const double>)>& statistic,
                            double level, std::size_t resamples, std::uint64_t seed) {
  if (values.empty()) throw std::invalid_argument("bootstrap_interval: empty sample");
  if (!(level > 0.0 && level < 1.0))
    throw std::invalid_argument("bootstrap_interval: level outside (0, 1)");
  if (resamples == 0) throw std::invalid_argument("bootstrap_interval: no resamples");
  std::vector<double> estimates, resample(values.size());
  estimates.reserve(resamples);
  std::uint64_t state = seed;
  const auto n = static_cast<unsigned __int128>(values.size());
  for (std::size_t b = 0; b < resamples; ++b) {
    // An index in [0, n) by Lemire's multiply-shift (no modulo bias worth the name at n < 2^32).
    for (double& v : resample) v = values[static_cast<std::size_t>((splitmix64(state) * n) >> 64)];
    estimates.push_back(statistic(resample));
  }
  const double tail = (1.0 - level) / 2.0;
  return {quantile(estimates, tail), quantile(estimates, 1.0 - tail)};
}

double mean(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("statistics: empty sample");
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

// Holm (1979): with p_(1) <= ... <= p_(m), adjusted p_(i) = max_{j <= i} min(1, (m - j + 1) p_(j)).
std::vector<double> holm_adjust(std::span<const double> p_values) {
  for (double p : p_values) {
    if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("holm_adjust: p outside [0, 1]");
  }
  std::vector<std::size_t> order(p_values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t l, std::size_t r) { return p_values[l] < p_values[r]; });
  std::vector<double> adjusted(p_values.size());
  double running_max = 0.0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto multiplier = static_cast<double>(order.size() - i);
    running_max = std::max(running_max, std::min(1.0, multiplier * p_values[order[i]]));
    adjusted[order[i]] = running_max;
  }
  return adjusted;
}

// R's friedman.test: with R_t the rank sum of treatment t over the n blocks, k treatments,
// statistic = 12 sum_t (R_t - n (k + 1) / 2)^2 / (n k (k + 1) - sum(t^3 - t) / (k - 1)), the
// tie sizes t taken within each block.
FriedmanResult friedman_test(const std::vector<std::vector<double>>& blocks) {
  if (blocks.empty()) throw std::invalid_argument("friedman_test: no blocks");
  const std::size_t treatments = blocks.front().size();
  if (treatments < 2) throw std::invalid_argument("friedman_test: fewer than two treatments");
  std::vector<double> rank_sums(treatments, 0.0);
  double ties = 0.0;
  for (const auto& block : blocks) {
    if (block.size() != treatments) throw std::invalid_argument("friedman_test: ragged blocks");
    const std::vector<double> ranks = average_ranks(block);
    for (std::size_t t = 0; t < treatments; ++t) rank_sums[t] += ranks[t];
    ties += tie_correction(block);
  }
  const auto n = static_cast<double>(blocks.size());
  const auto k = static_cast<double>(treatments);

  FriedmanResult result;
  result.blocks = blocks.size();
  double spread = 0.0;
  for (double sum : rank_sums) {
    result.mean_ranks.push_back(sum / n);
    spread += (sum - n * (k + 1.0) / 2.0) * (sum - n * (k + 1.0) / 2.0);
  }
  const double denominator = n * k * (k + 1.0) - ties / (k - 1.0);
  // Every block entirely tied leaves 0 / 0: no evidence, statistic 0.
  result.statistic = denominator > 0.0 ? 12.0 * spread / denominator : 0.0;
  result.p_value = blocks.size() > 1 ? chi_square_survival(result.statistic, k - 1.0) : 1.0;
  return result;
}

}  // namespace quadtune::reports
