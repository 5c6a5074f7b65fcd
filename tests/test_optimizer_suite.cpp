// The standard cases every registered optimizer must pass (docs/design.md section 3): invalid
// options are rejected, a zero budget makes no evaluation, the same seed gives the same trace,
// different seeds differ, the budget is never exceeded, and it converges on sphere and Rosenbrock.
// Each test runs on the problems of its list that the optimizer accepts (Optimizer::check):
// least-squares optimizers need a residual form, which rastrigin and ackley lack.

#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/optimizers/minimize.h"
#include "quadtune/optimizers/test_functions.h"
#include "tests/optimizer_cases.h"
#include "tests/suite_helpers.h"

namespace quadtune {
namespace {

using quadtune::testing::optimizer_cases;
using quadtune::testing::OptimizerCase;

// Wraps a problem so that every objective call, single or batched, and every residual (or
// residual Jacobian) call is counted.
struct CountedProblem {
  Problem problem;
  std::shared_ptr<std::size_t> calls = std::make_shared<std::size_t>(0);

  explicit CountedProblem(Problem base) : problem(std::move(base)) {
    auto objective = problem.objective;
    auto counter = calls;
    problem.objective = [objective, counter](std::span<const double> x) {
      ++*counter;
      return objective(x);
    };
    if (problem.has_residuals()) {
      auto residuals = problem.residuals;
      problem.residuals = [residuals, counter](std::span<const double> x, std::span<double> r,
                                               double& f) {
        ++*counter;
        return residuals(x, r, f);
      };
    }
    if (problem.has_residual_jacobian()) {
      auto jacobian = problem.residual_jacobian;
      problem.residual_jacobian = [jacobian, counter](std::span<const double> x,
                                                      std::span<double> r, std::span<double> j,
                                                      double& f) {
        ++*counter;
        return jacobian(x, r, j, f);
      };
    }
  }
};

class OptimizerSuite : public ::testing::TestWithParam<OptimizerCase> {
 protected:
  Optimizer make() const { return builtin_optimizers().make(GetParam().name); }
  Summary run(const std::string& problem, std::size_t budget, std::uint64_t seed) const {
    return minimize(make(), make_test_function(problem), {budget, seed, {}});
  }
  // The problems of `candidates` (test functions) that the optimizer accepts, in order.
  std::vector<std::string> accepted(std::initializer_list<const char*> candidates) const {
    const Optimizer optimizer = make();
    std::vector<std::string> out;
    for (const char* name : candidates)
      if (optimizer.check(make_test_function(name)).empty()) out.emplace_back(name);
    return out;
  }
  std::string first_accepted(std::initializer_list<const char*> candidates) const {
    const std::vector<std::string> all = accepted(candidates);
    return all.empty() ? std::string() : all.front();
  }
  double median_best(const std::string& problem, std::size_t budget) const {
    std::vector<double> best;
    for (std::uint64_t seed = 1; seed <= 5; ++seed)
      best.push_back(run(problem, budget, seed).best_f);
    std::sort(best.begin(), best.end());
    return best[2];
  }
};

TEST_P(OptimizerSuite, IsRegistered) {
  EXPECT_TRUE(builtin_optimizers().contains(GetParam().name));
  EXPECT_EQ(make().name(), GetParam().name);
  // The convergence tests' problems, and the fallback of every other test.
  for (const char* problem : {"sphere:10", "rosenbrock:5", "sphere:3"})
    EXPECT_EQ(make().check(make_test_function(problem)), "") << problem;
}

TEST_P(OptimizerSuite, RejectsInvalidOptions) {
  quadtune::testing::expect_invalid_options_rejected(GetParam().name, GetParam().invalid_options);
}

TEST_P(OptimizerSuite, ZeroBudgetMakesNoEvaluation) {
  CountedProblem counted(make_test_function("sphere:3"));
  const Summary s = minimize(make(), counted.problem, {0, 1, {}});
  EXPECT_EQ(*counted.calls, 0u);
  EXPECT_EQ(s.evaluations, 0u);
  EXPECT_EQ(s.termination, Termination::kBudgetExhausted);
  EXPECT_TRUE(s.best_x.empty());
}

TEST_P(OptimizerSuite, SameSeedGivesIdenticalHistory) {
  const std::string problem = first_accepted({"rastrigin:5", "rosenbrock:5"});
  const Summary a = run(problem, 600, 42);
  const Summary b = run(problem, 600, 42);
  EXPECT_EQ(a.history, b.history);
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST_P(OptimizerSuite, DifferentSeedsGiveDifferentHistories) {
  const std::string problem = first_accepted({"rastrigin:5", "rosenbrock:5"});
  const Summary a = run(problem, 600, 1);
  const Summary b = run(problem, 600, 2);
  EXPECT_NE(a.history, b.history);
}

TEST_P(OptimizerSuite, NeverExceedsTheBudget) {
  const std::vector<std::string> problems = accepted({"sphere:4", "rosenbrock:3", "ackley:6"});
  ASSERT_FALSE(problems.empty());
  for (const std::string& problem : problems) {
    for (std::size_t budget : {1u, 2u, 7u, 64u, 333u}) {
      CountedProblem counted(make_test_function(problem));
      const Summary s = minimize(make(), counted.problem, {budget, 5, {}});
      EXPECT_LE(*counted.calls, budget) << problem << " budget " << budget;
      EXPECT_EQ(s.evaluations, *counted.calls) << problem << " budget " << budget;
      if (s.termination == Termination::kBudgetExhausted) {
        const std::size_t slack = GetParam().unspent_per_dimension * counted.problem.dimension();
        if (slack == 0) {
          EXPECT_EQ(s.evaluations, budget);
        } else {
          EXPECT_GE(s.evaluations + slack, budget) << problem << " budget " << budget;
        }
      }
      // The history improves monotonically and ends at the best value.
      ASSERT_FALSE(s.history.empty());
      for (std::size_t i = 1; i < s.history.size(); ++i) {
        EXPECT_GT(s.history[i].first, s.history[i - 1].first);
        EXPECT_LT(s.history[i].second, s.history[i - 1].second);
      }
      EXPECT_EQ(s.history.back().second, s.best_f);
      EXPECT_EQ(s.best_f, make_test_function(problem).objective(s.best_x));
    }
  }
}

TEST_P(OptimizerSuite, StaysInsideTheBox) {
  CountedProblem counted(make_test_function(first_accepted({"rastrigin:4", "rosenbrock:4"})));
  Problem checked = counted.problem;
  auto objective = checked.objective;
  bool outside = false;
  auto check = [&](std::span<const double> x) {
    for (std::size_t i = 0; i < x.size(); ++i)
      outside = outside || x[i] < checked.lower[i] || x[i] > checked.upper[i];
  };
  checked.objective = [&](std::span<const double> x) {
    check(x);
    return objective(x);
  };
  checked.batch_objective = nullptr;
  if (checked.has_residuals()) {
    checked.residuals = [&, residuals = checked.residuals](std::span<const double> x,
                                                           std::span<double> r, double& f) {
      check(x);
      return residuals(x, r, f);
    };
  }
  if (checked.has_residual_jacobian()) {
    checked.residual_jacobian = [&, jacobian = checked.residual_jacobian](
                                    std::span<const double> x, std::span<double> r,
                                    std::span<double> j, double& f) {
      check(x);
      return jacobian(x, r, j, f);
    };
  }
  minimize(make(), checked, {500, 3, {}});
  EXPECT_FALSE(outside);
}

TEST_P(OptimizerSuite, ConvergesOnSphere10) {
  EXPECT_LT(median_best("sphere:10", GetParam().sphere_budget), GetParam().sphere_threshold);
}

TEST_P(OptimizerSuite, ConvergesOnRosenbrock5) {
  EXPECT_LT(median_best("rosenbrock:5", GetParam().rosenbrock_budget),
            GetParam().rosenbrock_threshold);
}

INSTANTIATE_TEST_SUITE_P(Registered, OptimizerSuite, ::testing::ValuesIn(optimizer_cases()),
                         [](const auto& info) {
                           return quadtune::testing::case_name(info.param.name);
                         });

// Every registered optimizer has a case, so none escapes the suite.
TEST(OptimizerSuiteCoverage, EveryRegisteredOptimizerHasACase) {
  const OptimizerRegistry registry = builtin_optimizers();
  for (const OptimizerInfo& info : registry.list()) {
    if (info.name.find('<') != std::string::npos) continue;  // a family such as nlopt:<ALGORITHM>
    // Multi-objective optimizers have their cases in tests/multi_objective_cases.h.
    if (!info.single_objective) continue;
    const bool listed = std::any_of(optimizer_cases().begin(), optimizer_cases().end(),
                                    [&](const OptimizerCase& c) { return c.name == info.name; });
    EXPECT_TRUE(listed) << info.name << " has no entry in tests/optimizer_cases.h";
  }
}

}  // namespace
}  // namespace quadtune
