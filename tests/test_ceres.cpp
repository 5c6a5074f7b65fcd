// The Ceres optimizers (optimizers/ceres_optimizer.h): convergence from Rosenbrock's standard
// start, the IRLS weights, diverged points, the budget, restarts and observer stops. The standard
// suite (test_optimizer_suite.cpp) runs them too.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/optimizers/gram_accumulation.h"
#include "quadtune/optimizers/minimize.h"
#include "quadtune/optimizers/observers.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/optimizers/residual_normal_equations.h"
#include "quadtune/optimizers/test_functions.h"
#include "quadtune/problems/problem_registry.h"

namespace quadtune {
namespace {

constexpr const char* kBoth[] = {"ceres", "ceres-autodiff"};

Optimizer make(const std::string& name, std::vector<OptionAssignment> options = {}) {
  return builtin_optimizers().make(name, options);
}

// Started where the problem says (the default start is random), without restarts.
const std::vector<OptionAssignment> kFromTheStart = {{"start", "centre"}, {"restarts", "false"}};

// The three ways of taking a Jacobian: `ceres` with each difference scheme, and `ceres-autodiff`.
struct Variant {
  const char* name;
  std::vector<OptionAssignment> options;
  std::string label() const {
    return options.empty() ? name : std::string(name) + " " + options.front().second;
  }
};
const Variant kVariants[] = {{"ceres", {{"differences", "forward"}}},
                             {"ceres", {{"differences", "central"}}},
                             {"ceres-autodiff", {}}};

std::vector<OptionAssignment> with(std::vector<OptionAssignment> a,
                                   const std::vector<OptionAssignment>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Counts every call of the problem's residual functions.
struct Calls {
  std::shared_ptr<std::size_t> residuals = std::make_shared<std::size_t>(0);
  std::shared_ptr<std::size_t> jacobians = std::make_shared<std::size_t>(0);
  std::size_t total() const { return *residuals + *jacobians; }
};

Problem counted(Problem p, const Calls& calls) {
  p.residuals = [r = p.residuals, c = calls.residuals](std::span<const double> x,
                                                       std::span<double> out, double& f) {
    ++*c;
    return r(x, out, f);
  };
  if (p.residual_jacobian)
    p.residual_jacobian = [r = p.residual_jacobian, c = calls.jacobians](
                              std::span<const double> x, std::span<double> out,
                              std::span<double> jacobian, double& f) {
      ++*c;
      return r(x, out, jacobian, f);
    };
  return p;
}

TEST(Ceres, RefusesProblemsWithoutWhatItNeeds) {
  for (const char* name : kBoth) {
    const std::string why = make(name).check(make_test_function("rastrigin:3"));
    EXPECT_NE(why.find("residuals"), std::string::npos) << name << ": " << why;
    EXPECT_THROW(minimize(make(name), make_test_function("ackley:2"), {10, 1, {}}),
                 std::invalid_argument);
  }
  Problem no_jacobian = make_test_function("rosenbrock:2");
  no_jacobian.residual_jacobian = nullptr;
  EXPECT_EQ(make("ceres").check(no_jacobian), "");
  EXPECT_NE(make("ceres-autodiff").check(no_jacobian).find("Jacobian"), std::string::npos);
}

// Levenberg-Marquardt solves Rosenbrock from (-1.2, 1) in 35 iterations, to 3e-24: 133
// evaluations with central differences (a trial point, then 4 for the Jacobian where it is
// accepted), 85 with forward differences (2 for the Jacobian), 60 with the exact Jacobian. The
// budget of 300 leaves room; without restarts it stops there.
TEST(Ceres, ConvergesOnRosenbrockFromTheStandardStart) {
  for (const Variant& v : kVariants) {
    const char* name = v.name;
    const Summary s = minimize(make(name, with(kFromTheStart, v.options)),
                               make_test_function("rosenbrock:2"), {300, 1, {}});
    EXPECT_EQ(s.termination, Termination::kConverged) << name << ": " << s.message;
    EXPECT_LT(s.best_f, 1e-10) << name;
    EXPECT_LT(s.evaluations, 300u) << name;
    EXPECT_EQ(s.history.front().first, 1u) << name;  // the start is evaluated first
    EXPECT_NEAR(s.history.front().second, 24.2, 1e-12) << name;
    EXPECT_EQ(s.restarts, 0u) << name;
    EXPECT_GT(s.generations, 0u) << name;
    if (std::string(name) == "ceres-autodiff") {
      EXPECT_GT(s.gradient_evaluations, 0u);
    } else {
      EXPECT_EQ(s.gradient_evaluations, 0u);
    }
    // With restarts (the default) it goes on until the budget is spent.
    const Summary again = minimize(make(name, with({{"start", "centre"}}, v.options)),
                                   make_test_function("rosenbrock:2"), {300, 1, {}});
    EXPECT_EQ(again.termination, Termination::kBudgetExhausted) << name;
    EXPECT_GE(again.restarts, 1u) << name;
    EXPECT_LE(again.best_f, s.best_f) << name;
  }
}

// f = ||r_1|| + ||r_2|| with r_1 = (x, 1) and r_2 = (2 (x - 2), 2): the sum of squares
// x^2 + 1 + 4 (x - 2)^2 + 4 is least at x = 1.6, f itself where its slope
// x / sqrt(x^2 + 1) + 2 (x - 2) / sqrt((x - 2)^2 + 1) vanishes, at x = 1.538.
Problem two_groups() {
  Problem p;
  p.name = "two-groups";
  p.lower = {-10.0};
  p.upper = {10.0};
  p.objective = [](std::span<const double> x) {
    return std::hypot(x[0], 1.0) + 2.0 * std::hypot(x[0] - 2.0, 1.0);
  };
  p.residual_count = 4;
  p.residual_groups = {2, 2};
  auto form = [objective = p.objective](std::span<const double> x, std::span<double> r,
                                        std::span<double> jacobian, double& f) {
    r[0] = x[0];
    r[1] = 1.0;
    r[2] = 2.0 * (x[0] - 2.0);
    r[3] = 2.0;
    if (!jacobian.empty()) {
      jacobian[0] = 1.0;
      jacobian[1] = 0.0;
      jacobian[2] = 2.0;
      jacobian[3] = 0.0;
    }
    f = objective(x);
    return true;
  };
  p.residuals = [form](std::span<const double> x, std::span<double> r, double& f) {
    return form(x, r, {}, f);
  };
  p.residual_jacobian = form;
  return p;
}

double two_groups_slope(double x) {
  return x / std::hypot(x, 1.0) + 2.0 * (x - 2.0) / std::hypot(x - 2.0, 1.0);
}

// Tight tolerances, for the fixed points: with Ceres' defaults LM stops 1e-4 short.
TEST(Ceres, IrlsMinimizesTheSumOfNormsNotOfSquares) {
  const std::vector<OptionAssignment> tight =
      with(kFromTheStart, {{"function_tolerance", "1e-15"}, {"parameter_tolerance", "1e-14"}});
  std::vector<OptionAssignment> squares_only = tight;
  squares_only.emplace_back("irls", "false");
  for (const char* name : kBoth) {
    const Summary irls = minimize(make(name, tight), two_groups(), {400, 1, {}});
    ASSERT_EQ(irls.termination, Termination::kConverged) << name << ": " << irls.message;
    EXPECT_LT(std::abs(two_groups_slope(irls.best_x[0])), 1e-6) << name << " " << irls.best_x[0];
    const Summary squares = minimize(make(name, squares_only), two_groups(), {400, 1, {}});
    ASSERT_EQ(squares.termination, Termination::kConverged) << name;
    // Unweighted, LM heads for the least-squares minimizer 1.6 (and reaches it: its last step is
    // 1.6e-4); the best f it saw is on the way there, at 1.59984.
    EXPECT_NEAR(squares.best_x[0], 1.6, 1e-3) << name;
    EXPECT_LT(irls.best_f, squares.best_f - 1e-3) << name;
  }
}

// Rosenbrock whose residuals are undefined (a "diverged simulation", objective 1e6) wherever
// x_2 < -2: the first LM trial from (-1.2, 1), the Gauss-Newton step to (1, -3.84), lands there,
// and started at (-1.2, -2 + 1e-7) the first central difference Jacobian's stencil crosses
// x_2 = -2 (a forward one does not, and finds its trial there).
Problem rosenbrock_with_a_diverging_region(std::shared_ptr<std::size_t> diverged) {
  Problem p = make_test_function("rosenbrock:2");
  p.name = "rosenbrock-diverging";
  auto defined = [](std::span<const double> x) { return x[1] >= -2.0; };
  p.objective = [objective = p.objective, defined](std::span<const double> x) {
    return defined(x) ? objective(x) : 1e6;
  };
  p.residuals = [r = p.residuals, defined, diverged](std::span<const double> x,
                                                     std::span<double> out, double& f) {
    if (defined(x)) return r(x, out, f);
    ++*diverged;
    std::fill(out.begin(), out.end(), std::numeric_limits<double>::quiet_NaN());
    f = 1e6;
    return false;
  };
  p.residual_jacobian = [r = p.residual_jacobian, defined, diverged](
                            std::span<const double> x, std::span<double> out,
                            std::span<double> jacobian, double& f) {
    if (defined(x)) return r(x, out, jacobian, f);
    ++*diverged;
    f = 1e6;
    return false;
  };
  return p;
}

TEST(Ceres, ADivergedPointNeitherAbortsNorPoisonsTheRun) {
  for (const Variant& v : kVariants) {
    const std::string name = v.label();
    for (const std::vector<double>& start :
         {std::vector<double>{-1.2, 1.0}, std::vector<double>{-1.2, -2.0 + 1e-7}}) {
      auto diverged = std::make_shared<std::size_t>(0);
      Problem p = rosenbrock_with_a_diverging_region(diverged);
      p.start = start;
      const Summary s = minimize(make(v.name, with(kFromTheStart, v.options)), p, {400, 1, {}});
      EXPECT_GT(*diverged, 0u) << name << " from " << start[1];
      EXPECT_EQ(s.termination, Termination::kConverged) << name << ": " << s.message;
      EXPECT_LT(s.best_f, 1e-10) << name << " from " << start[1];
      EXPECT_LE(s.evaluations, 400u);
    }
  }
}

TEST(Ceres, ADivergedStartIsReplacedByARandomOne) {
  for (const char* name : kBoth) {
    auto diverged = std::make_shared<std::size_t>(0);
    Problem p = rosenbrock_with_a_diverging_region(diverged);
    p.start = {0.0, -3.0};  // undefined
    const Summary s = minimize(make(name, kFromTheStart), p, {400, 3, {}});
    EXPECT_NE(s.termination, Termination::kFailed) << name << ": " << s.message;
    EXPECT_GE(s.restarts, 1u) << name;
    EXPECT_LT(s.best_f, 1e-10) << name;
  }
}

// A quadrotor problem started at gains where its simulation diverges (Kp_phitheta = 40,
// Ki_phitheta = 10, Kd_phitheta = 0 on loop:attitude): a few random starts, then LM, within 60
// evaluations of 2.5 ms.
TEST(Ceres, StartsAgainWhereTheQuadrotorDiverges) {
  Problem attitude = make_problem("loop:attitude");
  attitude.start = {40.0, 10.0, 0.0};
  std::vector<double> r(attitude.residual_count);
  double f = 0;
  ASSERT_FALSE(attitude.residuals(attitude.start, r, f)) << "the start must diverge";
  const Summary s = minimize(make("ceres", {{"start", "centre"}}), attitude, {60, 1, {}});
  EXPECT_EQ(s.termination, Termination::kBudgetExhausted) << s.message;
  EXPECT_LE(s.evaluations, 60u);
  EXPECT_GE(s.restarts, 1u);
  EXPECT_TRUE(std::isfinite(s.best_f));
  EXPECT_LT(s.best_f, f);  // better than the diverged start's penalty
}

// The minimum of (x_1^2 - 9)^2 + (x_2 + 2)^2 over [0, 1]^2 is the corner (1, 0), f = 68: the
// steps are projected onto the box, and at a bound the difference stencil turns one-sided (central:
// second order, exact on these quadratics; forward: pointing into the box), so every point
// evaluated stays inside.
TEST(Ceres, StaysInsideTheBoxAndStopsAtTheActiveBounds) {
  for (const Variant& v : kVariants) {
    const std::string name = v.label();
    Problem p;
    p.name = "corner";
    p.lower = {0.0, 0.0};
    p.upper = {1.0, 1.0};
    p.residual_count = 2;
    auto outside = std::make_shared<std::size_t>(0);
    auto form = [outside, lower = p.lower, upper = p.upper](std::span<const double> x,
                                                            std::span<double> r,
                                                            std::span<double> j, double& f) {
      for (std::size_t i = 0; i < 2; ++i) *outside += x[i] < lower[i] || x[i] > upper[i];
      r[0] = x[0] * x[0] - 9.0;
      r[1] = x[1] + 2.0;
      if (!j.empty()) {
        j[0] = 2.0 * x[0];
        j[1] = 0.0;
        j[2] = 0.0;
        j[3] = 1.0;
      }
      f = r[0] * r[0] + r[1] * r[1];
      return true;
    };
    p.objective = [form](std::span<const double> x) {
      double r[2], f = 0;
      form(x, r, {}, f);
      return f;
    };
    p.residuals = [form](std::span<const double> x, std::span<double> r, double& f) {
      return form(x, r, {}, f);
    };
    p.residual_jacobian = form;
    const Summary s = minimize(make(v.name, with(kFromTheStart, v.options)), p, {200, 1, {}});
    EXPECT_EQ(s.termination, Termination::kConverged) << name << ": " << s.message;
    EXPECT_EQ(*outside, 0u) << name;
    EXPECT_NEAR(s.best_f, 68.0, 1e-9) << name;
    EXPECT_EQ(s.best_x, (std::vector<double>{1.0, 0.0})) << name;
  }
}

// A difference Jacobian takes n evaluations forward, 2n central (n + 1 and 2n + 1 at a new
// start), and none is begun that the budget cannot finish: at most that many are left unspent.
// Exact Jacobians spend all.
TEST(Ceres, BudgetIsNeverExceededAndSpentWhereItCanBe) {
  for (const Variant& v : kVariants) {
    const std::string name = v.name;
    const bool forward = v.label() == "ceres forward";
    const std::size_t stencil = forward ? 3 : 2 * 3;
    for (const char* problem : {"sphere:3", "rosenbrock:3"}) {
      for (std::size_t budget : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u, 13u, 50u, 333u}) {
        const Calls calls;
        const Summary s = minimize(make(v.name, v.options),
                                   counted(make_test_function(problem), calls), {budget, 2, {}});
        const std::string what = v.label() + " " + problem + " budget " + std::to_string(budget);
        EXPECT_EQ(s.termination, Termination::kBudgetExhausted) << what << ": " << s.message;
        EXPECT_EQ(s.evaluations, calls.total()) << what;
        EXPECT_LE(s.evaluations, budget) << what;
        EXPECT_GE(s.evaluations, 1u) << what;  // the start, at least
        if (std::string(name) == "ceres-autodiff") {
          EXPECT_EQ(s.evaluations, budget) << what;
          EXPECT_EQ(s.gradient_evaluations, *calls.jacobians) << what;
        } else {
          EXPECT_GE(s.evaluations + stencil, budget) << what;
          EXPECT_EQ(*calls.jacobians, 0u) << what;
          if (budget < 1 + stencil) {
            EXPECT_EQ(s.evaluations, 1u) << what;  // 1 + n or 1 + 2n for a Jacobian
          }
        }
      }
    }
  }
}

TEST(Ceres, RestartsUntilTheBudgetIsSpent) {
  for (const char* name : kBoth) {
    const Summary with = minimize(make(name), make_test_function("sphere:3"), {300, 4, {}});
    EXPECT_EQ(with.termination, Termination::kBudgetExhausted) << name;
    EXPECT_GE(with.restarts, 10u) << name;  // LM solves sphere in one step from anywhere
    const Summary without =
        minimize(make(name, {{"restarts", "false"}}), make_test_function("sphere:3"), {300, 4, {}});
    EXPECT_EQ(without.termination, Termination::kConverged) << name;
    EXPECT_EQ(without.restarts, 0u) << name;
    EXPECT_LT(without.evaluations, 300u) << name;
    // A random start (the default) differs with the seed, the centre does not.
    const Summary a = minimize(make(name, {{"restarts", "false"}}),
                               make_test_function("rosenbrock:3"), {300, 1, {}});
    const Summary b = minimize(make(name, {{"restarts", "false"}}),
                               make_test_function("rosenbrock:3"), {300, 2, {}});
    EXPECT_NE(a.history.front(), b.history.front()) << name;
    const Summary c =
        minimize(make(name, kFromTheStart), make_test_function("rosenbrock:3"), {300, 1, {}});
    const Summary d =
        minimize(make(name, kFromTheStart), make_test_function("rosenbrock:3"), {300, 2, {}});
    EXPECT_EQ(c.history, d.history) << name;
  }
}

TEST(Ceres, AnObserverStopsTheRun) {
  for (const char* name : kBoth) {
    TargetObserver target(1e-8);
    const Summary s = minimize(make(name, {{"start", "centre"}}),
                               make_test_function("rosenbrock:2"), {100000, 1, {&target}});
    EXPECT_EQ(s.termination, Termination::kStoppedByObserver) << name;
    EXPECT_LE(s.best_f, 1e-8) << name;
    EXPECT_LT(s.evaluations, 300u) << name;
  }
  // A stop in the middle of a difference Jacobian: the first stencil point (-1.2 + 1.2e-6, 1)
  // already improves on the start's 24.2.
  TargetObserver early(24.2 - 1e-6);
  const Summary s = minimize(make("ceres", {{"start", "centre"}}),
                             make_test_function("rosenbrock:2"), {100000, 1, {&early}});
  EXPECT_EQ(s.termination, Termination::kStoppedByObserver);
  EXPECT_EQ(s.evaluations, 2u);
}

// The compressed rows are the model they compress: for any step d, ||A d + a||^2 equals
// sum_g w_g^2 ||J_g d + r_g||^2 to rounding, with a group whose Jacobian is rank-deficient (a
// column of zeros, two equal columns), one where r lies outside J's range, and uneven weights.
// The normal equations' inner loop gives the plain row-by-row sums, bit for bit, for the
// quadrotor's column counts (kept in registers) and any other (the generic loop), added to what
// G and b already hold.
TEST(ResidualNormalEquations, AccumulationIsThePlainSumOfEveryRow) {
  std::mt19937_64 random(7);
  std::normal_distribution<double> normal;
  for (std::size_t n : {1u, 3u, 5u, 12u, 18u}) {
    const std::size_t rows = 301;
    std::vector<double> jacobian(rows * n), r(rows);
    for (double& v : jacobian) v = normal(random);
    for (double& v : r) v = normal(random);
    std::vector<double> gram(n * n), cross(n);
    for (double& v : gram) v = normal(random);
    for (double& v : cross) v = normal(random);
    std::vector<double> expected_gram = gram, expected_cross = cross;
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        expected_cross[j] += jacobian[i * n + j] * r[i];
        for (std::size_t k = 0; k < n; ++k)
          expected_gram[j * n + k] += jacobian[i * n + j] * jacobian[i * n + k];
      }
    // Symmetric to begin with, as a Gram matrix is (the register path mirrors its triangle).
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t k = 0; k < j; ++k) {
        gram[j * n + k] = gram[k * n + j];
        expected_gram[j * n + k] = expected_gram[k * n + j];
      }
    accumulate_normal_equations(jacobian.data(), r.data(), rows, n, gram.data(), cross.data());
    EXPECT_EQ(gram, expected_gram) << "n = " << n;
    EXPECT_EQ(cross, expected_cross) << "n = " << n;
  }
}

TEST(ResidualNormalEquations, CompressedRowsGiveTheSameModel) {
  constexpr std::size_t n = 4;
  const std::vector<std::size_t> ends = {30, 31, 80};
  std::mt19937_64 random(11);
  std::normal_distribution<double> normal;
  std::vector<double> r(ends.back()), jacobian(ends.back() * n);
  for (double& v : r) v = normal(random);
  for (double& v : jacobian) v = normal(random);
  for (std::size_t i = 0; i < 30; ++i) {
    jacobian[i * n + 3] = 0.0;                  // gain 3 moves none of group 0's residuals
    jacobian[i * n + 2] = jacobian[i * n + 1];  // and gains 1 and 2 move them alike
  }
  ResidualNormalEquations equations(ends, n);
  for (bool rank_deficient : {false, true}) {
    // Then gain 3 moves no residual at all: G itself is singular.
    if (rank_deficient)
      for (std::size_t i = 0; i < ends.back(); ++i) jacobian[i * n + 3] = 0.0;
    equations.set(r, jacobian);
    for (const std::vector<double>& w :
         {std::vector<double>{1.0, 1.0, 1.0}, std::vector<double>{0.3, 40.0, 1e-3}}) {
      std::vector<double> a(n + 1), compressed((n + 1) * n);
      equations.compressed(w, a, compressed);
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(compressed[n * n + i], 0.0);
      for (int trial = 0; trial < 20; ++trial) {
        std::vector<double> d(n);
        for (double& v : d) v = trial == 0 ? 0.0 : 10.0 * normal(random);
        double full = 0.0, small = 0.0;
        for (std::size_t g = 0, begin = 0; g < ends.size(); begin = ends[g++])
          for (std::size_t i = begin; i < ends[g]; ++i) {
            double v = r[i];
            for (std::size_t j = 0; j < n; ++j) v += jacobian[i * n + j] * d[j];
            full += w[g] * w[g] * v * v;
          }
        for (std::size_t k = 0; k <= n; ++k) {
          double v = a[k];
          for (std::size_t j = 0; j < n; ++j) v += compressed[k * n + j] * d[j];
          small += v * v;
        }
        EXPECT_NEAR(small, full, 1e-11 * full) << "weights " << w[1] << ", trial " << trial;
      }
      // A point without a Jacobian: the norm from the groups' squares alone.
      std::vector<double> squares(ends.size());
      equations.squares(r, squares);
      double full = 0.0;
      for (std::size_t g = 0, begin = 0; g < ends.size(); begin = ends[g++])
        for (std::size_t i = begin; i < ends[g]; ++i) full += w[g] * w[g] * r[i] * r[i];
      EXPECT_NEAR(scaled_residual_norm(w, squares), std::sqrt(full), 1e-13 * std::sqrt(full));
    }
  }
}

// Keeps every point evaluated.
class Points : public Observer {
 public:
  bool on_evaluation(std::span<const double> x, double, const Progress&) override {
    points.emplace_back(x.begin(), x.end());
    return false;
  }
  std::vector<std::vector<double>> points;
};

// With compression (the default) Ceres solves the same LM step as from all the residuals, up to
// rounding: on `step` from the centre, the first trial point (after the start and its 12-point
// stencil) agrees with the uncompressed run's to 1e-6, with IRLS weights and without.
TEST(Ceres, CompressedResidualsTakeTheSameStep) {
  const Problem step = make_problem("step");
  for (const char* irls : {"true", "false"}) {
    std::vector<std::vector<double>> trial, start;
    for (const char* compress : {"true", "false"}) {
      Points points;
      minimize(make("ceres", {{"start", "centre"}, {"irls", irls}, {"compress", compress}}), step,
               {14, 1, {&points}});
      ASSERT_EQ(points.points.size(), 14u) << compress;
      trial.push_back(points.points.back());
      start.push_back(points.points.front());
    }
    EXPECT_EQ(start[0], start[1]);
    EXPECT_NE(trial[0], start[0]);  // a step was taken
    for (std::size_t j = 0; j < trial[0].size(); ++j)
      EXPECT_NEAR(trial[0][j], trial[1][j], 1e-6 * std::max(1.0, std::abs(trial[1][j])))
          << "gain " << j << ", irls " << irls;
  }
}

// Stops a run at its `at`-th evaluation.
class StopAt : public Observer {
 public:
  explicit StopAt(std::size_t at) : at_(at) {}
  bool on_evaluation(std::span<const double>, double, const Progress& p) override {
    return p.evaluations >= at_;
  }

 private:
  std::size_t at_;
};

void expect_same_record(const Summary& a, const Summary& b, const std::string& what) {
  EXPECT_EQ(a.termination, b.termination) << what;
  EXPECT_EQ(a.message, b.message) << what;
  EXPECT_EQ(a.evaluations, b.evaluations) << what;
  EXPECT_EQ(a.restarts, b.restarts) << what;
  EXPECT_EQ(a.generations, b.generations) << what;
  EXPECT_EQ(a.best_f, b.best_f) << what;
  EXPECT_EQ(a.best_x, b.best_x) << what;
  EXPECT_EQ(a.history, b.history) << what;
}

// `ceres` evaluates each difference Jacobian's stencil, and each trial point, as one batch of the
// problem's batch residuals (the quadrotor's lanes), on `step` a trial point with the first 7
// points of its forward stencil (Problem::lanes). Its record is the same, bit for bit, as with
// the residuals taken one point at a time on the scalar path (the same problem without batch
// residuals), and as without the stencil points evaluated ahead (lanes 1): forward and central
// on `step`, forward on robust:step+climb, and stopped by an observer in the middle of a stencil
// (the evaluations after the stop are not counted).
TEST(Ceres, BatchedJacobiansGiveTheScalarPathsRecord) {
  struct Case {
    const char* problem;
    const char* differences;
    std::size_t budget;
  };
  for (const Case& c : {Case{"step", "forward", 60}, Case{"step", "central", 60},
                        Case{"robust:step+climb", "forward", 27}}) {
    const Problem batched = make_problem(c.problem);
    ASSERT_TRUE(batched.batch_residuals);
    Problem scalar = batched;
    scalar.batch_residuals = nullptr;
    const Optimizer ceres = make("ceres", {{"differences", c.differences}});
    const std::string what = std::string(c.problem) + " " + c.differences;
    Problem one_lane = batched;
    one_lane.lanes = 1;
    const Summary a = minimize(ceres, batched, {c.budget, 3, {}});
    const Summary b = minimize(ceres, scalar, {c.budget, 3, {}});
    EXPECT_GE(a.evaluations, c.budget - 13) << what;
    expect_same_record(a, b, what);
    expect_same_record(a, minimize(ceres, one_lane, {c.budget, 3, {}}), what + " in one lane");
    StopAt stop_a(6), stop_b(6);  // the fifth point of the first stencil
    const Summary sa = minimize(ceres, batched, {c.budget, 3, {&stop_a}});
    const Summary sb = minimize(ceres, scalar, {c.budget, 3, {&stop_b}});
    EXPECT_EQ(sa.termination, Termination::kStoppedByObserver) << what;
    EXPECT_EQ(sa.evaluations, 6u) << what;
    expect_same_record(sa, sb, what + " stopped");
  }
}

}  // namespace
}  // namespace quadtune
