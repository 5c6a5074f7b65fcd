// The standard cases every multi-objective optimizer must pass, as tests/test_optimizer_suite.cpp
// holds them for the single-objective ones: invalid options are rejected, a zero budget makes no
// evaluation, the budget is spent exactly and never exceeded, the same seed gives the same front
// and hypervolume history and different seeds differ, every point stays in the box, the front is
// the non-dominated set of what was evaluated, and it reaches a hypervolume on zdt1:10.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/optimizers/minimize.h"
#include "quadtune/optimizers/mo_test_functions.h"
#include "quadtune/optimizers/test_functions.h"
#include "tests/multi_objective_cases.h"
#include "tests/suite_helpers.h"

namespace quadtune {
namespace {

using quadtune::testing::multi_objective_cases;
using quadtune::testing::MultiObjectiveCase;

// zdt1:N with every evaluated point counted and kept, single or batched.
struct RecordedProblem {
  MultiObjectiveProblem problem;
  std::shared_ptr<std::vector<std::vector<double>>> points =
      std::make_shared<std::vector<std::vector<double>>>();
  std::shared_ptr<std::vector<std::vector<double>>> values =
      std::make_shared<std::vector<std::vector<double>>>();

  explicit RecordedProblem(MultiObjectiveProblem base) : problem(std::move(base)) {
    auto objective = problem.objective;
    auto points_seen = points;
    auto values_seen = values;
    problem.objective = [objective, points_seen, values_seen](std::span<const double> x,
                                                              std::span<double> f) {
      objective(x, f);
      points_seen->emplace_back(x.begin(), x.end());
      values_seen->emplace_back(f.begin(), f.end());
    };
    problem.batch_objective = nullptr;  // a loop over the counted objective
  }
};

class MultiObjectiveSuite : public ::testing::TestWithParam<MultiObjectiveCase> {
 protected:
  Optimizer make() const { return builtin_optimizers().make(GetParam().name); }
  MultiObjectiveSummary run(const std::string& problem, std::size_t budget,
                            std::uint64_t seed) const {
    return minimize(make(), make_mo_test_function(problem), {budget, seed, {}});
  }
};

TEST_P(MultiObjectiveSuite, IsRegisteredAsMultiObjective) {
  EXPECT_TRUE(builtin_optimizers().contains(GetParam().name));
  EXPECT_EQ(make().name(), GetParam().name);
  EXPECT_TRUE(make().multi_objective());
  EXPECT_EQ(make().check(make_mo_test_function("zdt1:10")), "");
}

TEST_P(MultiObjectiveSuite, RejectsInvalidOptions) {
  quadtune::testing::expect_invalid_options_rejected(GetParam().name, GetParam().invalid_options);
}

TEST_P(MultiObjectiveSuite, RefusesASingleObjectiveProblemUnlessItSolvesBoth) {
  const Optimizer optimizer = make();
  if (optimizer.single_objective()) {
    EXPECT_NO_THROW(minimize(optimizer, make_test_function("sphere:3"), {10, 1, {}}));
  } else {
    EXPECT_THROW(minimize(optimizer, make_test_function("sphere:3"), {10, 1, {}}),
                 std::invalid_argument);
  }
}

TEST_P(MultiObjectiveSuite, ZeroBudgetMakesNoEvaluation) {
  RecordedProblem recorded(make_mo_test_function("zdt1:3"));
  const MultiObjectiveSummary s = minimize(make(), recorded.problem, {0, 1, {}});
  EXPECT_TRUE(recorded.points->empty());
  EXPECT_EQ(s.summary.evaluations, 0u);
  EXPECT_EQ(s.summary.termination, Termination::kBudgetExhausted);
  EXPECT_TRUE(s.front.empty());
  EXPECT_EQ(s.hypervolume, 0.0);
}

TEST_P(MultiObjectiveSuite, SameSeedGivesTheSameFrontAndHistory) {
  const MultiObjectiveSummary a = run("zdt1:5", 600, 42);
  const MultiObjectiveSummary b = run("zdt1:5", 600, 42);
  ASSERT_EQ(a.front.size(), b.front.size());
  for (std::size_t i = 0; i < a.front.size(); ++i) {
    EXPECT_EQ(a.front[i].x, b.front[i].x);
    EXPECT_EQ(a.front[i].f, b.front[i].f);
    EXPECT_EQ(a.front[i].evaluation, b.front[i].evaluation);
  }
  EXPECT_EQ(a.hypervolume_history, b.hypervolume_history);
  EXPECT_EQ(a.summary.history, b.summary.history);
}

TEST_P(MultiObjectiveSuite, DifferentSeedsGiveDifferentFronts) {
  EXPECT_NE(run("zdt1:5", 600, 1).hypervolume_history, run("zdt1:5", 600, 2).hypervolume_history);
}

TEST_P(MultiObjectiveSuite, SpendsExactlyTheBudgetAndKeepsTheNonDominatedSet) {
  for (std::size_t budget : {1u, 2u, 7u, 64u, 333u}) {
    RecordedProblem recorded(make_mo_test_function("zdt1:4"));
    const MultiObjectiveSummary s = minimize(make(), recorded.problem, {budget, 5, {}});
    EXPECT_EQ(recorded.points->size(), budget) << budget;
    EXPECT_EQ(s.summary.evaluations, budget) << budget;
    EXPECT_EQ(s.summary.termination, Termination::kBudgetExhausted) << budget;
    // The front is exactly the non-dominated set of every evaluated objective vector.
    std::vector<double> all;
    for (const auto& f : *recorded.values) all.insert(all.end(), f.begin(), f.end());
    const std::vector<std::size_t> kept = non_dominated_indices(all, 2);
    ASSERT_EQ(s.front.size(), kept.size()) << budget;
    for (const ParetoPoint& p : s.front) {
      EXPECT_EQ(p.f, recorded.values->at(p.evaluation - 1)) << budget;
      EXPECT_EQ(p.x, recorded.points->at(p.evaluation - 1)) << budget;
    }
    // The hypervolume grows at each entry and ends at the front's (no entry while no point lies
    // inside the reference box).
    for (std::size_t i = 1; i < s.hypervolume_history.size(); ++i) {
      EXPECT_GT(s.hypervolume_history[i].first, s.hypervolume_history[i - 1].first);
      EXPECT_GT(s.hypervolume_history[i].second, s.hypervolume_history[i - 1].second);
    }
    std::vector<double> front_values;
    for (const ParetoPoint& p : s.front)
      front_values.insert(front_values.end(), p.f.begin(), p.f.end());
    EXPECT_EQ(*s.hypervolume, s.reference->hypervolume(front_values));
    if (*s.hypervolume > 0.0) {
      EXPECT_EQ(s.hypervolume_history.back().second, *s.hypervolume);
    } else {
      EXPECT_TRUE(s.hypervolume_history.empty());
    }
    // The summary's best point is the front's lowest first objective.
    EXPECT_EQ(s.summary.best_f, s.front.front().f[0]);
  }
}

TEST_P(MultiObjectiveSuite, StaysInsideTheBox) {
  RecordedProblem recorded(make_mo_test_function("zdt1:6"));
  minimize(make(), recorded.problem, {500, 3, {}});
  for (const std::vector<double>& x : *recorded.points)
    for (double v : x) {
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0);
    }
}

TEST_P(MultiObjectiveSuite, ReachesAHypervolumeOnZdt1) {
  std::vector<double> volumes;
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
    volumes.push_back(*run(GetParam().zdt1, GetParam().zdt1_budget, seed).hypervolume);
  std::sort(volumes.begin(), volumes.end());
  EXPECT_GT(volumes[2], GetParam().zdt1_hypervolume);
  EXPECT_LE(volumes[4], mo_test_function_front_hypervolume("zdt1"));
}

INSTANTIATE_TEST_SUITE_P(Registered, MultiObjectiveSuite,
                         ::testing::ValuesIn(multi_objective_cases()), [](const auto& info) {
                           return quadtune::testing::case_name(info.param.name);
                         });

// Every registered multi-objective optimizer, and each multi-objective member of a family that
// lists its members, has a case.
TEST(MultiObjectiveSuiteCoverage, EveryMultiObjectiveOptimizerHasACase) {
  auto listed = [](const std::string& name) {
    return std::any_of(multi_objective_cases().begin(), multi_objective_cases().end(),
                       [&](const MultiObjectiveCase& c) { return c.name == name; });
  };
  for (const OptimizerInfo& info : builtin_optimizers().list()) {
    for (const OptimizerInfo& member : info.members) {
      if (member.multi_objective) {
        EXPECT_TRUE(listed(member.name)) << member.name;
      }
    }
    if (info.name.find('<') != std::string::npos || !info.multi_objective) continue;
    EXPECT_TRUE(listed(info.name)) << info.name << " has no entry in tests/multi_objective_cases.h";
  }
}

}  // namespace
}  // namespace quadtune
