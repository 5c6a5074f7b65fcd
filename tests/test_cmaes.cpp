// cmaes (optimizers/cmaes.h): the eigen-decomposition it relies on, Table 1's parameters, the
// boundary penalty, covariance learning against sep-CMA-ES on the rotated ellipsoid, Rosenbrock,
// the IPOP and BIPOP schedules and whole generations as batches. The standard suite
// (test_optimizer_suite.cpp) runs it too.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "quadtune/optimizers/cmaes_boundary.h"
#include "quadtune/optimizers/cmaes_state.h"
#include "quadtune/optimizers/ellipsoid.h"
#include "quadtune/optimizers/minimize.h"
#include "quadtune/optimizers/observers.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/optimizers/symmetric_eigen.h"
#include "quadtune/optimizers/test_functions.h"
#include "tests/run_helpers.h"

namespace quadtune {
namespace {

using quadtune::testing::first_below;
using quadtune::testing::generation_sizes;

Optimizer make(std::vector<OptionAssignment> options = {}) {
  return builtin_optimizers().make("cmaes", options);
}

// A = Q diag(lambda) Q^T with Q orthogonal (the ellipsoid's rotation) and eigenvalues spanning
// 1e-12 to 1: Jacobi recovers them to relative accuracy and an orthonormal basis.
TEST(SymmetricEigen, RecoversAnIllConditionedSpectrum) {
  constexpr std::size_t n = 8;
  const std::vector<double> q = ellipsoid_rotation(n);
  std::vector<double> lambda(n), a(n * n, 0.0);
  for (std::size_t k = 0; k < n; ++k) lambda[k] = std::pow(10.0, -12.0 * k / (n - 1.0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t k = 0; k < n; ++k) a[i * n + j] += q[k * n + i] * lambda[k] * q[k * n + j];
  std::vector<double> values(n), vectors(n * n);
  symmetric_eigen(a, n, values, vectors);
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  for (std::size_t k = 0; k < n; ++k)
    EXPECT_NEAR(sorted[k] / lambda[k], 1.0, 1e-3) << k;  // 1e-12 of the largest: still 3 digits
  EXPECT_NEAR(sorted[0], 1.0, 1e-14);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t l = 0; l < n; ++l) {
      double dot = 0.0;
      for (std::size_t i = 0; i < n; ++i) dot += vectors[i * n + k] * vectors[i * n + l];
      EXPECT_NEAR(dot, k == l ? 1.0 : 0.0, 1e-13) << k << " " << l;
    }
  // B diag(values) B^T = A.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      double sum = 0.0;
      for (std::size_t k = 0; k < n; ++k)
        sum += vectors[i * n + k] * values[k] * vectors[j * n + k];
      EXPECT_NEAR(sum, a[i * n + j], 1e-14) << i << " " << j;
    }
}

// The ellipsoids: f* = 0 at 0, condition 1e6 along the axes or the rotated ones, and the gradient
// and residual form agree with f (central differences, and f = sum r^2).
TEST(Ellipsoid, RotatedAxesCarryTheConditionAndTheDerivativesAgree) {
  constexpr std::size_t n = 6;
  const std::vector<double> r = ellipsoid_rotation(n);
  for (const char* name : {"ellipsoid:6", "ellipsoid_rotated:6"}) {
    const Problem p = make_test_function(name);
    EXPECT_EQ(p.objective(std::vector<double>(n, 0.0)), 0.0) << name;
    const bool rotated = std::string(name) == "ellipsoid_rotated:6";
    // Along its first and last axes f is x^2 and 1e6 x^2.
    std::vector<double> first(n), last(n);
    for (std::size_t j = 0; j < n; ++j) {
      first[j] = rotated ? r[0 * n + j] : (j == 0 ? 1.0 : 0.0);
      last[j] = rotated ? r[(n - 1) * n + j] : (j == n - 1 ? 1.0 : 0.0);
    }
    EXPECT_NEAR(p.objective(first), 1.0, 1e-12) << name;
    EXPECT_NEAR(p.objective(last), 1e6, 1e-6) << name;

    const std::vector<double> x = {0.3, -1.2, 2.0, 0.7, -0.4, 1.1};
    std::vector<double> g(n), residuals(n);
    const double f = p.gradient(x, g);
    EXPECT_EQ(f, p.objective(x)) << name;
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<double> up = x, down = x;
      up[j] += 1e-6;
      down[j] -= 1e-6;
      EXPECT_NEAR(g[j], (p.objective(up) - p.objective(down)) / 2e-6, 1e-6 * std::abs(g[j]) + 1e-3)
          << name << " " << j;
    }
    double fr = 0.0, squares = 0.0;
    ASSERT_TRUE(p.residuals(x, residuals, fr));
    for (double v : residuals) squares += v * v;
    EXPECT_EQ(fr, f) << name;
    EXPECT_NEAR(squares, f, 1e-12 * f) << name;
  }
  // The rotation is orthogonal and not the identity.
  double off_diagonal = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < n; ++k) {
      double dot = 0.0;
      for (std::size_t j = 0; j < n; ++j) dot += r[i * n + j] * r[k * n + j];
      EXPECT_NEAR(dot, i == k ? 1.0 : 0.0, 1e-14);
      if (i != k) off_diagonal = std::max(off_diagonal, std::abs(r[i * n + k]));
    }
  EXPECT_GT(off_diagonal, 0.1);
}

// Table 1 of Hansen's tutorial at n = 10, lambda = 10, its formulas evaluated by hand:
// w'_i = ln 5.5 - ln i, mueff = (sum_1^5 w'_i)^2 / sum_1^5 w'_i^2 = 3.1672, c1 = 2 / (11.3^2 +
// mueff) = 0.015284, c_mu = 2 (mueff - 2 + 1 / mueff) / (12^2 + mueff) = 0.020154,
// c_sigma = (mueff + 2) / (n + mueff + 5) = 0.28443, d_sigma = 1 + c_sigma, c_c = (4 + mueff / n)
// / (n + 4 + 2 mueff / n) = 0.29499.
TEST(CmaesParameters, AreThoseOfTable1) {
  const CmaesParameters p = cmaes_parameters(10, 10, false);
  EXPECT_EQ(p.mu, 5u);
  EXPECT_NEAR(p.mueff, 3.1672, 1e-4);
  EXPECT_NEAR(p.c1, 0.015284, 1e-6);
  EXPECT_NEAR(p.cmu, 0.020154, 1e-6);
  EXPECT_NEAR(p.cs, 0.28443, 1e-5);
  EXPECT_NEAR(p.damps, 1.28443, 1e-5);
  EXPECT_NEAR(p.cc, 0.29499, 1e-5);
  EXPECT_NEAR(p.chi_n, std::sqrt(10.0) * (1.0 - 1.0 / 40.0 + 1.0 / 2100.0), 1e-15);
  // The positive weights sum to 1, decreasing; the negative ones to -min(1 + c1 / c_mu,
  // 1 + 2 mueff^- / (mueff + 2), (1 - c1 - c_mu) / (n c_mu)) = -min(1.7583, 2.5440, 4.7859)
  // (mueff^- = (sum_6^10 w'_i)^2 / sum_6^10 w'_i^2 = 3.9891).
  double positive = 0.0, negative = 0.0;
  for (std::size_t i = 0; i < 10; ++i) {
    (i < 5 ? positive : negative) += p.weights[i];
    if (i > 0) {
      EXPECT_LT(p.weights[i], p.weights[i - 1]);
    }
  }
  EXPECT_NEAR(positive, 1.0, 1e-15);
  EXPECT_NEAR(negative, -1.7583, 1e-4);
  // sep-CMA-ES learns (n + 2) / 3 = 4 times faster.
  const CmaesParameters sep = cmaes_parameters(10, 10, true);
  EXPECT_NEAR(sep.c1, 4.0 * p.c1, 1e-15);
  EXPECT_NEAR(sep.cmu, 4.0 * p.cmu, 1e-15);
}

// No penalty while the mean is inside the box, and none on a point inside it; once the mean is
// outside, every coordinate has a positive weight and a point outside pays for its distance.
TEST(CmaesBoundary, PenalisesTheRepairDistanceOnceTheMeanLeavesTheBox) {
  const CmaesParameters p = cmaes_parameters(2, 6, false);
  const std::vector<double> values = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  CmaesBoundaryPenalty inside(p);
  inside.adapt(values, CmaesState(p, {0.5, 0.5}, 0.3, false));
  EXPECT_EQ(inside.weights(), (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(inside.penalty(std::vector<double>{1.5, -2.0}), 0.0);

  CmaesBoundaryPenalty outside(p);
  outside.adapt(values, CmaesState(p, {1.2, 0.5}, 0.3, false));
  const std::vector<double> w = outside.weights();
  EXPECT_GT(w[0], 0.0);
  EXPECT_GT(w[1], 0.0);
  EXPECT_EQ(outside.penalty(std::vector<double>{0.25, 1.0}), 0.0);
  EXPECT_DOUBLE_EQ(outside.penalty(std::vector<double>{1.5, -2.0}), w[0] * 0.25 + w[1] * 4.0);
}

// f = (x_0 - 10)^2 + sum_{i>0} x_i^2 on [-5, 5]^4: the minimum is on the face x_0 = 5, f* = 25.
// Beyond the face f is flat in x_0 (the repaired point is evaluated), so without the penalty the
// mean would drift away along x_0; with it, one run converges to the face.
TEST(Cmaes, ConvergesOntoAFaceOfTheBox) {
  Problem p;
  p.name = "face";
  p.lower.assign(4, -5.0);
  p.upper.assign(4, 5.0);
  p.objective = [](std::span<const double> x) {
    double f = (x[0] - 10.0) * (x[0] - 10.0);
    for (std::size_t i = 1; i < x.size(); ++i) f += x[i] * x[i];
    return f;
  };
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Summary s = minimize(make({{"restarts", "none"}}), p, {20000, seed, {}});
    EXPECT_EQ(s.termination, Termination::kConverged) << seed << ": " << s.message;
    EXPECT_EQ(s.message.find("tolupsigma"), std::string::npos) << seed;
    EXPECT_LT(s.best_f - 25.0, 1e-10) << seed;
    EXPECT_EQ(s.best_x[0], 5.0) << seed;
  }
}

// Covariance learning. On ellipsoid_rotated:10 (condition 1e6) full CMA-ES reaches 1e-8 within
// 6,000 evaluations for seeds 1..5 (measured: 4,085 to 4,422); sep-CMA-ES (a diagonal C, the
// separable-only search) ends the same budget of 10,000 above 1 (measured: 212 to 2,860), while
// on the separable ellipsoid:10 it reaches 1e-8 within 3,000 (measured: 2,073 to 2,244), faster
// than full CMA-ES, so it is the rotation it cannot follow.
TEST(Cmaes, LearnsTheRotationThatASeparableSearchCannot) {
  const Problem rotated = make_test_function("ellipsoid_rotated:10");
  const Problem separable = make_test_function("ellipsoid:10");
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Summary full = minimize(make(), rotated, {10000, seed, {}});
    EXPECT_LE(first_below(full, 1e-8), 6000u) << seed << ": " << full.best_f;
    const Summary diagonal =
        minimize(make({{"covariance", "diagonal"}}), rotated, {10000, seed, {}});
    EXPECT_EQ(diagonal.evaluations, 10000u);
    EXPECT_GT(diagonal.best_f, 1.0) << seed;
    const Summary on_axes =
        minimize(make({{"covariance", "diagonal"}}), separable, {10000, seed, {}});
    EXPECT_LE(first_below(on_axes, 1e-8), 3000u) << seed << ": " << on_axes.best_f;
  }
}

// rosenbrock:10 to 1e-10 within 10,000 evaluations: seeds 1..20 reach it by 5,182 to 7,381
// evaluations, except seed 3, whose first run ends in the local minimum near (-1, 1, ..., 1) and
// whose second (IPOP, lambda 20) has not finished by then.
TEST(Cmaes, SolvesRosenbrock10WithinTenThousandEvaluations) {
  const Problem rosenbrock = make_test_function("rosenbrock:10");
  std::size_t solved = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed)
    solved += first_below(minimize(make(), rosenbrock, {10000, seed, {}}), 1e-10) <= 10000;
  EXPECT_GE(solved, 9u);
}

// IPOP: each run evaluates whole generations of its lambda, and each restart doubles lambda
// (8 at n = 5, then 16, 32, ...). Without restarts the first run's end is the optimization's.
TEST(Cmaes, IpopDoublesThePopulationAtEachRestart) {
  TraceRecorder trace;
  const Summary s = minimize(make(), make_test_function("rastrigin:5"), {20000, 1, {&trace}});
  ASSERT_GE(s.restarts, 3u);
  std::vector<std::size_t> sizes = generation_sizes(trace);
  sizes.pop_back();               // the last generation may be cut short by the budget
  std::vector<std::size_t> runs;  // the distinct sizes, in order
  for (std::size_t size : sizes)
    if (runs.empty() || runs.back() != size) runs.push_back(size);
  ASSERT_GE(runs.size(), 3u);
  EXPECT_EQ(runs.front(), 8u);
  for (std::size_t r = 1; r < runs.size(); ++r) EXPECT_EQ(runs[r], 2 * runs[r - 1]) << r;

  const Summary once =
      minimize(make({{"restarts", "none"}}), make_test_function("rastrigin:5"), {20000, 1, {}});
  EXPECT_EQ(once.termination, Termination::kConverged);
  EXPECT_EQ(once.message.rfind("cmaes: ", 0), 0u) << once.message;
  EXPECT_EQ(once.restarts, 0u);
  EXPECT_LT(once.evaluations, 20000u);
}

// BIPOP: after the first run and one large restart, small-population runs (lambda between the
// default 8 and half the last large one) alternate with ever larger ones, the small regime never
// spending more than the large one before its next run.
TEST(Cmaes, BipopAlternatesSmallAndLargePopulations) {
  TraceRecorder trace;
  minimize(make({{"restarts", "bipop"}}), make_test_function("rastrigin:5"), {20000, 1, {&trace}});
  std::vector<std::size_t> sizes = generation_sizes(trace);
  sizes.pop_back();
  std::size_t largest = 0;
  bool small_after_large = false;
  for (std::size_t size : sizes) {
    EXPECT_GE(size, 8u);
    if (largest >= 16 && size < largest) {
      small_after_large = true;
      EXPECT_LE(size, largest / 2);
    }
    largest = std::max(largest, size);
  }
  EXPECT_TRUE(small_after_large);
  EXPECT_GE(largest, 32u);
}

// Every generation goes to the batch objective whole: lambda = 10 points at n = 10.
TEST(Cmaes, EvaluatesWholeGenerationsAsOneBatch) {
  Problem p = make_test_function("sphere:10");
  std::vector<std::size_t> batches;
  p.batch_objective = [&batches, objective = p.objective](const PointSet& points,
                                                          std::span<double> values) {
    batches.push_back(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) values[i] = objective(points[i]);
  };
  minimize(make({{"restarts", "none"}}), p, {1000, 1, {}});
  ASSERT_GE(batches.size(), 50u);
  for (std::size_t size : batches) EXPECT_EQ(size, 10u);
}

}  // namespace
}  // namespace quadtune
