// The Lévy steps (optimizers/levy.h) and the moves of the two flower pollination variants
// (optimizers/fpa.h, optimizers/fpa_yang.h). The standard suite covers the rest.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "quadtune/optimizers/fpa.h"
#include "quadtune/optimizers/fpa_yang.h"
#include "quadtune/optimizers/levy.h"
#include "quadtune/optimizers/test_functions.h"

namespace quadtune {
namespace {

TEST(Levy, MantegnaSigmaForLambdaOneAndAHalf) {
  // [Gamma(2.5) sin(0.75 pi) / (Gamma(1.25) 1.5 2^0.25)]^(2/3) = 0.69657450255769...
  EXPECT_NEAR(mantegna_sigma(1.5), 0.6966, 1e-4);
  EXPECT_NEAR(mantegna_sigma(1.5), 0.6965745025576967, 1e-12);
  // lambda = 1: Gamma(2) sin(pi/2) / (Gamma(1) 1 2^0) = 1.
  EXPECT_NEAR(mantegna_sigma(1.0), 1.0, 1e-12);
  EXPECT_TRUE(is_valid_levy_index(1.5));
  EXPECT_FALSE(is_valid_levy_index(0.0));
  EXPECT_FALSE(is_valid_levy_index(2.0));
}

class LevySamples : public ::testing::Test {
 protected:
  static constexpr double kLambda = 1.5;
  static constexpr int kCount = 200000;

  static void SetUpTestSuite() {
    Random random(12345);
    const double sigma = mantegna_sigma(kLambda);
    samples_.resize(kCount);
    for (double& s : samples_) s = levy_step(random, kLambda, sigma);
  }
  static double fraction_beyond(double x) {
    return static_cast<double>(std::count_if(samples_.begin(), samples_.end(),
                                             [x](double s) { return std::abs(s) > x; })) /
           kCount;
  }
  static double median(std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
  }
  static inline std::vector<double> samples_;
};

TEST_F(LevySamples, HaveAHeavyTail) {
  // A normal with the same median |s| (its median |x| is 0.6745 sigma) is practically never
  // beyond 10; about 1.3% of the Lévy steps are.
  std::vector<double> magnitudes(samples_.size());
  std::transform(samples_.begin(), samples_.end(), magnitudes.begin(),
                 [](double s) { return std::abs(s); });
  const double normal_sigma = median(magnitudes) / 0.6744897501960817;
  const double normal_beyond_10 = std::erfc(10.0 / (normal_sigma * std::numbers::sqrt2));
  EXPECT_LT(normal_beyond_10 * kCount, 1e-6);
  EXPECT_GT(fraction_beyond(10.0), 0.005);
}

TEST_F(LevySamples, TailDecaysWithExponentLambda) {
  // P(|s| > x) ~ C x^-lambda, so P(|s| > x) / P(|s| > 2x) -> 2^lambda = 2.83 (2 for lambda = 1,
  // 4 for lambda = 2). Mantegna's ratio has that tail exactly: for large x it is set by |v| near
  // 0, where P(|v| < a) ~ 2 phi(0) a, giving C = 2 phi(0) E|u|^lambda.
  const double exponent = std::log2(fraction_beyond(5.0) / fraction_beyond(10.0));
  EXPECT_NEAR(exponent, kLambda, 0.12);
  const double sigma = mantegna_sigma(kLambda);
  const double abs_u_moment = std::pow(sigma, kLambda) * std::pow(2.0, kLambda / 2.0) *
                              std::tgamma((kLambda + 1.0) / 2.0) / std::sqrt(std::numbers::pi);
  const double c = 2.0 * std::numbers::inv_sqrtpi / std::numbers::sqrt2 * abs_u_moment;
  EXPECT_NEAR(fraction_beyond(10.0) / (c * std::pow(10.0, -kLambda)), 1.0, 0.1);
}

TEST_F(LevySamples, AreSymmetric) {
  EXPECT_NEAR(median(samples_), 0.0, 0.015);
  const double positive = static_cast<double>(std::count_if(samples_.begin(), samples_.end(),
                                                            [](double s) { return s > 0; })) /
                          kCount;
  EXPECT_NEAR(positive, 0.5, 0.006);
  const auto above =
      std::count_if(samples_.begin(), samples_.end(), [](double s) { return s > 5; });
  const auto below =
      std::count_if(samples_.begin(), samples_.end(), [](double s) { return s < -5; });
  EXPECT_NEAR(static_cast<double>(above) / static_cast<double>(below), 1.0, 0.1);
}

// A population of given points and a context on sphere:3 to draw from.
class PollinationMoves : public ::testing::Test {
 protected:
  static constexpr std::size_t kDimension = 3;
  static constexpr int kDraws = 300;

  PollinationMoves() : problem_(make_test_function("sphere:3")), context_(problem_, 0, 7, {}) {}

  Population population(const std::vector<std::vector<double>>& points) {
    Population flowers(points.size(), kDimension);
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::copy(points[i].begin(), points[i].end(), flowers.point(i).begin());
      flowers.value(i) = problem_.objective(points[i]);
    }
    return flowers;
  }
  template <class Algorithm>
  std::vector<double> propose(const Algorithm& algorithm, const Population& flowers,
                              std::size_t i) {
    std::vector<double> candidate(kDimension);
    algorithm.propose(context_, flowers, flowers.best(), i, candidate);
    return candidate;
  }
  static std::vector<double> as_vector(std::span<const double> x) { return {x.begin(), x.end()}; }

  Problem problem_;
  Context context_;
};

TEST_F(PollinationMoves, FpaLeavesAnIdenticalPopulationUnchanged) {
  // Both moves step along a difference of two flowers: x_best - x_r (eq. 18), x_p - x_q (eq. 24).
  FpaOptions options;
  options.switch_probability = 0.5;
  const Fpa fpa(options);
  const std::vector<double> c = {0.3, -1.2, 2.0};
  const Population flowers = population(std::vector<std::vector<double>>(10, c));
  for (int draw = 0; draw < kDraws; ++draw) EXPECT_EQ(propose(fpa, flowers, draw % 10), c);
}

TEST_F(PollinationMoves, FpaGlobalMovePartnerIsAnotherFlower) {
  // Always global (rand > 0). Every flower but 0 sits at x_best, so x_best - x_r = 0 for every
  // r != 0 and flower 0 cannot move; with r = 0 allowed it would.
  FpaOptions options;
  options.switch_probability = 0.0;
  const Fpa fpa(options);
  std::vector<std::vector<double>> points(10, {0.5, 0.5, 0.5});
  points[0] = {3.0, -3.0, 3.0};
  const Population flowers = population(points);
  for (int draw = 0; draw < kDraws; ++draw) EXPECT_EQ(propose(fpa, flowers, 0), points[0]);
}

TEST_F(PollinationMoves, FpaLocalMoveStartsAtTheBestAndUsesTwoOtherFlowers) {
  // Always local (rand > 1 never). Flower 0 is far away; the others are distinct and within
  // 0.1 of 0, so x_best + beta (x_p - x_q) with p != q, both != 0, stays within 0.2 of x_best
  // and differs from it.
  FpaOptions options;
  options.switch_probability = 1.0;
  const Fpa fpa(options);
  std::vector<std::vector<double>> points = {{4.0, 4.0, 4.0}};
  for (int k = 1; k < 10; ++k) {
    const double t = 0.02 * (k - 5);
    points.push_back({t, -t, 0.5 * t});
  }
  const Population flowers = population(points);
  const std::vector<double> best = as_vector(flowers.point(flowers.best()));
  for (int draw = 0; draw < kDraws; ++draw) {
    const std::vector<double> candidate = propose(fpa, flowers, 0);
    EXPECT_NE(candidate, best);
    for (std::size_t j = 0; j < kDimension; ++j) EXPECT_NEAR(candidate[j], best[j], 0.2);
  }
}

TEST_F(PollinationMoves, FpaFullFlowerConstancyCopiesTheBest) {
  FpaOptions options;
  options.switch_probability = 1.0;
  options.flower_constancy = 1.0;  // beta = 0
  const Fpa fpa(options);
  const Population flowers = population({{1, 2, 3}, {0.1, 0.2, 0.3}, {-1, -2, -3}, {2, 2, 2}});
  for (int draw = 0; draw < kDraws; ++draw)
    EXPECT_EQ(propose(fpa, flowers, draw % 4), as_vector(flowers.point(1)));
}

TEST_F(PollinationMoves, FpaYangGlobalMoveStepsAlongTheLineToTheBest) {
  // Always global (rand < 1). x_i + gamma L (g* - x_i), coordinate by coordinate: a coordinate
  // where x_i already equals g* stays, the others move, by Lévy multiples of either sign
  // (Mantegna's steps are symmetric), and the best flower itself stays.
  FpaYangOptions options;
  options.switch_probability = 1.0;
  const FpaYang yang(options);
  const Population flowers = population({{0.0, 0.0, 0.0}, {2.0, 0.0, -1.0}, {1.0, 1.0, 1.0}});
  int toward = 0;
  for (int draw = 0; draw < kDraws; ++draw) {
    const std::vector<double> candidate = propose(yang, flowers, 1);
    EXPECT_EQ(candidate[1], 0.0);
    EXPECT_NE(candidate[0], 2.0);
    EXPECT_NE(candidate[2], -1.0);
    toward += candidate[0] < 2.0;
    EXPECT_EQ(propose(yang, flowers, 0), as_vector(flowers.point(0)));
  }
  EXPECT_GT(toward, kDraws / 4);
  EXPECT_LT(toward, 3 * kDraws / 4);
}

TEST_F(PollinationMoves, FpaYangLocalMoveUsesTwoDistinctFlowers) {
  // Always local (rand < 0 never). With two flowers a and b, j != k forces x_j - x_k = +-(a - b),
  // so x_a moves along a - b by eps in [0, 1) of it, never by 0; with equal flowers, not at all.
  FpaYangOptions options;
  options.switch_probability = 0.0;
  const FpaYang yang(options);
  const std::vector<double> a = {1.0, -1.0, 0.5}, b = {0.0, 1.0, 0.5};
  const Population pair = population({a, b});
  for (int draw = 0; draw < kDraws; ++draw) {
    const std::vector<double> candidate = propose(yang, pair, 0);
    const double step = candidate[0] - a[0];  // eps (x_j - x_k)[0], x_j - x_k = +-(1, -2, 0)
    EXPECT_NE(step, 0.0);
    EXPECT_LT(std::abs(step), 1.0);
    EXPECT_NEAR(candidate[1] - a[1], -2.0 * step, 1e-12);
    EXPECT_EQ(candidate[2], a[2]);
  }
  const Population same = population({a, a, a});
  for (int draw = 0; draw < kDraws; ++draw) EXPECT_EQ(propose(yang, same, draw % 3), a);
}

}  // namespace
}  // namespace quadtune
