// pagmo:<algorithm>: every member keeps the exact budget and the box, the budget may end a run
// inside the first population or inside a batch, a converged run restarts (and a flat one cannot
// spin), schedules span the budget, seeds reproduce, and options are checked and reach pagmo.
// The standard suite (tests/optimizer_cases.h) covers cmaes, xnes, de, sade, pso_gen and sga.

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/optimizers/minimize.h"
#include "quadtune/optimizers/observers.h"
#include "quadtune/optimizers/pagmo_optimizer.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/optimizers/test_functions.h"
#include "tests/error_of.h"

namespace quadtune {
namespace {

Optimizer make(const std::string& member, std::vector<OptionAssignment> options = {}) {
  return builtin_optimizers().make("pagmo:" + member, options);
}

using quadtune::testing::error_of;

// Counts every point evaluated (one by one or in batches), keeps their values, records the
// batch sizes, and notes any point outside the box.
struct Watched {
  Problem problem;
  struct Log {
    std::vector<double> values;
    std::vector<std::size_t> batches;
    bool outside = false;
  };
  std::shared_ptr<Log> log = std::make_shared<Log>();

  explicit Watched(Problem base) : problem(std::move(base)) {
    auto objective = problem.objective;
    auto log_ = log;
    const auto lower = problem.lower, upper = problem.upper;
    auto f = [=](std::span<const double> x) {
      for (std::size_t i = 0; i < x.size(); ++i)
        if (!(x[i] >= lower[i] && x[i] <= upper[i])) log_->outside = true;
      const double value = objective(x);
      log_->values.push_back(value);
      return value;
    };
    problem.objective = f;
    problem.batch_objective = [=](const PointSet& points, std::span<double> values) {
      log_->batches.push_back(points.size());
      for (std::size_t i = 0; i < points.size(); ++i) values[i] = f(points[i]);
    };
  }
  std::size_t calls() const { return log->values.size(); }
  double best() const { return *std::min_element(log->values.begin(), log->values.end()); }
};

TEST(Pagmo, ListsEveryMember) {
  const std::vector<std::string> members = PagmoOptimizer::member_names();
  for (const char* m :
       {"cmaes", "xnes", "de", "sade", "de1220", "pso", "pso_gen", "sga", "sea", "bee_colony",
        "gwo", "ihs", "simulated_annealing", "gaco", "compass_search", "mbh"})
    EXPECT_NE(std::find(members.begin(), members.end(), m), members.end()) << m;
  const OptimizerRegistry registry = builtin_optimizers();
  const auto& list = registry.list();
  const auto family = std::find_if(list.begin(), list.end(), [](const OptimizerInfo& i) {
    return i.name == "pagmo:<algorithm>";
  });
  ASSERT_NE(family, list.end());
  // The single-objective members, then the multi-objective nsga2, moead and nspso.
  ASSERT_EQ(family->members.size(), members.size() + 3);
  for (std::size_t i = 0; i < members.size(); ++i) {
    EXPECT_EQ(family->members[i].name, "pagmo:" + members[i]);
    EXPECT_TRUE(registry.contains("pagmo:" + members[i]));
    EXPECT_EQ(make(members[i]).name(), "pagmo:" + members[i]);
  }
  // de's own parameters are listed with pagmo's defaults, and only de's.
  const auto& de = family->members[2].options;
  const auto has = [&](const char* key) {
    return std::any_of(de.begin(), de.end(), [&](const OptionDoc& o) { return o.key == key; });
  };
  EXPECT_TRUE(has("F") && has("CR") && has("variant") && has("population") && has("restarts"));
  EXPECT_FALSE(has("omega"));
  for (const char* m : {"nsga2", "moead", "nspso"}) {
    const std::string name = "pagmo:" + std::string(m);
    EXPECT_TRUE(registry.contains(name));
    EXPECT_TRUE(registry.make(name).multi_objective()) << name;
    EXPECT_FALSE(registry.make(name).single_objective()) << name;
  }
  EXPECT_FALSE(registry.contains("pagmo:maco"));
}

TEST(Pagmo, EveryMemberKeepsTheExactBudgetAndTheBox) {
  for (const std::string& member : PagmoOptimizer::member_names()) {
    for (const char* problem : {"sphere:5", "rastrigin:5"}) {
      for (std::size_t budget : {1u, 9u, 400u}) {
        Watched watched(make_test_function(problem));
        const Summary s = minimize(make(member), watched.problem, {budget, 3, {}});
        const std::string what = member + " " + problem + " " + std::to_string(budget);
        EXPECT_EQ(s.termination, Termination::kBudgetExhausted) << what << ": " << s.message;
        EXPECT_EQ(watched.calls(), budget) << what;
        EXPECT_EQ(s.evaluations, budget) << what;
        EXPECT_FALSE(watched.log->outside) << what;
        // The best is the Context's: the least value of every point evaluated.
        EXPECT_EQ(s.best_f, watched.best()) << what;
        EXPECT_EQ(s.best_f, make_test_function(problem).objective(s.best_x)) << what;
      }
    }
  }
}

TEST(Pagmo, EveryMemberDependsOnTheSeedOnly) {
  const Problem rastrigin = make_test_function("rastrigin:4");
  for (const std::string& member : PagmoOptimizer::member_names()) {
    const Summary a = minimize(make(member), rastrigin, {500, 7, {}});
    const Summary b = minimize(make(member), rastrigin, {500, 7, {}});
    const Summary c = minimize(make(member), rastrigin, {500, 8, {}});
    EXPECT_EQ(a.history, b.history) << member;
    EXPECT_EQ(a.best_x, b.best_x) << member;
    EXPECT_EQ(a.restarts, b.restarts) << member;
    EXPECT_NE(a.history, c.history) << member;
  }
}

TEST(Pagmo, BudgetBelowThePopulationEndsInsideIt) {
  // de's 20 and gaco's 63 individuals, one by one and as one batch.
  for (const char* member : {"de", "gaco"}) {
    for (const char* batch : {"true", "false"}) {
      Watched watched(make_test_function("sphere:4"));
      const Summary s = minimize(make(member, {{"batch", batch}}), watched.problem, {7, 2, {}});
      EXPECT_EQ(s.termination, Termination::kBudgetExhausted) << member << " " << batch;
      EXPECT_EQ(s.evaluations, 7u);
      EXPECT_EQ(watched.calls(), 7u);
      EXPECT_EQ(s.best_f, watched.best());
      // Batched, the population is one call, cut at the budget.
      if (std::string(batch) == "true") {
        EXPECT_EQ(watched.log->batches, std::vector<std::size_t>{7}) << member;
      } else {
        EXPECT_TRUE(watched.log->batches.empty()) << member;
      }
    }
  }
}

TEST(Pagmo, BudgetHitInsideABatch) {
  // pso_gen evaluates its whole swarm of 20 as one batch per generation, gaco its 63 ants: the
  // budget falls 13 points into the second batch.
  for (const auto& [member, population] : {std::pair{"pso_gen", 20u}, std::pair{"gaco", 63u}}) {
    Watched watched(make_test_function("rosenbrock:3"));
    const std::size_t budget = 2 * population + 13;
    const Summary s = minimize(make(member), watched.problem, {budget, 4, {}});
    EXPECT_EQ(s.termination, Termination::kBudgetExhausted) << member;
    EXPECT_EQ(s.evaluations, budget) << member;
    EXPECT_EQ(watched.calls(), budget) << member;
    EXPECT_EQ(watched.log->batches, (std::vector<std::size_t>{population, population, 13}))
        << member;
    EXPECT_EQ(s.best_f, watched.best()) << member;
    EXPECT_EQ(s.history.back().second, s.best_f);
  }
}

TEST(Pagmo, BatchedPopulationsAreTheSerialOnes) {
  // pagmo draws a population's points from its seed alone, so batching changes how they are
  // evaluated, not which: de (whose generations are serial) gives the same run either way.
  const Problem rastrigin = make_test_function("rastrigin:5");
  const Summary batched = minimize(make("de", {{"batch", "true"}}), rastrigin, {800, 5, {}});
  const Summary serial = minimize(make("de", {{"batch", "false"}}), rastrigin, {800, 5, {}});
  EXPECT_EQ(batched.history, serial.history);
  EXPECT_EQ(batched.best_x, serial.best_x);
}

TEST(Pagmo, ConvergedRunsRestartUntilTheBudget) {
  // On sphere:3 cmaes meets pagmo's ftol = 1e-6 within a few hundred evaluations, then starts
  // again from a fresh population; compass_search ends at its stop_range.
  const Problem sphere = make_test_function("sphere:3");
  for (const char* member : {"cmaes", "de", "compass_search", "mbh"}) {
    const Summary restarted = minimize(make(member), sphere, {4000, 1, {}});
    EXPECT_EQ(restarted.termination, Termination::kBudgetExhausted) << member;
    EXPECT_EQ(restarted.evaluations, 4000u) << member;
    EXPECT_GE(restarted.restarts, 1u) << member;
    const Summary once = minimize(make(member, {{"restarts", "false"}}), sphere, {4000, 1, {}});
    EXPECT_EQ(once.termination, Termination::kConverged) << member << ": " << once.message;
    EXPECT_LT(once.evaluations, 4000u) << member;
    EXPECT_EQ(once.restarts, 0u) << member;
    EXPECT_NE(once.message.find("stopped by itself"), std::string::npos) << once.message;
    // The restarted run continues the same stream: its first run is the single one.
    EXPECT_LE(restarted.best_f, once.best_f) << member;
  }
}

TEST(Pagmo, AFlatObjectiveCannotSpin) {
  // cmaes returns from evolve() without evaluating anything when its population is flat; every
  // restart evaluates a fresh population, so the budget still ends the run.
  Problem flat = make_test_function("sphere:4");
  flat.objective = [](std::span<const double>) { return 1.0; };
  flat.batch_objective = nullptr;
  for (const char* member : {"cmaes", "xnes", "de"}) {
    const Summary s = minimize(make(member, {{"population", "10"}}), flat, {1000, 1, {}});
    EXPECT_EQ(s.termination, Termination::kBudgetExhausted) << member;
    EXPECT_EQ(s.evaluations, 1000u) << member;
    EXPECT_GE(s.restarts, 10u) << member;
  }
}

TEST(Pagmo, SchedulesSpanTheBudget) {
  // gwo, ihs, gaco and simulated annealing run one schedule over the whole budget: no restart.
  // With pagmo's nominal lengths (one generation; 10 temperatures of 100 evaluations at n = 5)
  // they would end early and restart many times.
  const Problem sphere = make_test_function("sphere:5");
  for (const char* member : {"gwo", "ihs", "gaco", "simulated_annealing"}) {
    for (std::size_t budget : {300u, 3001u}) {
      const Summary s = minimize(make(member), sphere, {budget, 2, {}});
      EXPECT_EQ(s.termination, Termination::kBudgetExhausted) << member << " " << budget;
      EXPECT_EQ(s.evaluations, budget) << member;
      EXPECT_EQ(s.restarts, 0u) << member << " " << budget;
    }
  }
  // And the schedule is used: gwo's encircling shrinks to 0 at the budget, so it converges.
  EXPECT_LT(minimize(make("gwo"), sphere, {3000, 2, {}}).best_f, 1e-6);
}

TEST(Pagmo, ParametersReachPagmo) {
  const Problem rastrigin = make_test_function("rastrigin:4");
  const std::vector<std::pair<std::string, OptionAssignment>> changes = {
      {"cmaes", {"sigma0", "0.1"}},
      {"xnes", {"eta_mu", "0.5"}},
      {"de", {"F", "0.5"}},
      {"sade", {"variant_adptv", "2"}},
      {"de1220", {"allowed_variants", "2"}},
      {"pso", {"omega", "0.5"}},
      {"pso_gen", {"neighb_type", "1"}},
      {"sga", {"mutation", "gaussian"}},
      {"bee_colony", {"limit", "2"}},
      {"ihs", {"phmcr", "0.5"}},
      {"simulated_annealing", {"Ts", "1"}},
      {"gaco", {"ker", "20"}},
      {"compass_search", {"start_range", "0.3"}},
      {"mbh", {"perturb", "0.3"}},
      {"de", {"population", "30"}}};
  for (const auto& [member, change] : changes) {
    const Summary base = minimize(make(member), rastrigin, {400, 3, {}});
    const Summary changed = minimize(make(member, {change}), rastrigin, {400, 3, {}});
    EXPECT_NE(base.history, changed.history) << member << "." << change.first;
    EXPECT_NE(base.options.dump(), changed.options.dump()) << member;
  }
}

TEST(Pagmo, ObserverStopsCrossPagmo) {
  TargetObserver target(1e-3);
  const std::vector<Observer*> observers = {&target};
  for (const char* member : {"cmaes", "pso_gen", "sga"}) {
    const Summary s = minimize(make(member), make_test_function("sphere:3"), {20000, 1, observers});
    EXPECT_EQ(s.termination, Termination::kStoppedByObserver) << member;
    EXPECT_LE(s.best_f, 1e-3) << member;
    EXPECT_LT(s.evaluations, 20000u) << member;
  }
}

TEST(Pagmo, InvalidOptionsGetOneClearMessage) {
  const auto message = [](const std::string& member, std::vector<OptionAssignment> options) {
    return error_of([&] { make(member, options); });
  };
  EXPECT_NE(error_of([] {
              builtin_optimizers().make("pagmo:maco");
            }).find("unknown pagmo algorithm (valid: cmaes, xnes, de, sade"),
            std::string::npos);
  EXPECT_EQ(message("de", {{"F", "1.5"}}), "pagmo:de: F must lie in [0, 1]");
  EXPECT_EQ(message("de", {{"population", "4"}}),
            "pagmo:de: de needs a population of at least 5, got 4");
  EXPECT_EQ(message("gaco", {{"population", "20"}}),
            "pagmo:gaco: gaco needs a population of at least ker = 63, got 20");
  EXPECT_NE(message("pso", {{"neighb_param", "1"}}).find("at least 2 with the lbest"),
            std::string::npos);
  EXPECT_NE(message("pso", {{"population", "3"}, {"neighb_param", "8"}}).find("neighb_param / 2"),
            std::string::npos);
  EXPECT_NE(message("sga", {{"crossover", "sbx"}, {"population", "21"}}).find("even"),
            std::string::npos);
  EXPECT_NE(message("de1220", {{"allowed_variants", "2,x"}}).find("allowed_variants"),
            std::string::npos);
  EXPECT_NE(message("cmaes", {{"cc", "2"}}).find("cc must be -1 (automatic) or in [0, 1]"),
            std::string::npos);
  EXPECT_NE(message("de", {{"omega", "0.5"}}).find("unknown option 'omega'"), std::string::npos);
  // cmaes and xnes take 0 for Hansen's population, 4 + floor(3 ln n) and at least 5.
  EXPECT_EQ(message("cmaes", {{"population", "0"}}), "");
  const PagmoOptimizer cmaes(PagmoOptimizer::defaults("cmaes"));
  EXPECT_EQ(cmaes.population_size(2), 6u);
  EXPECT_EQ(cmaes.population_size(12), 11u);
  EXPECT_EQ(cmaes.population_size(1), 5u);
}

}  // namespace
}  // namespace quadtune
