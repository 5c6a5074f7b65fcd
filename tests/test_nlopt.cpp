// nlopt:<ALGORITHM>: names, the exact budget, seeds, gradients, restarts and observer stops.

#include <gtest/gtest.h>
#include <malloc.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "quadtune/optimizers/minimize.h"
#include "quadtune/optimizers/nlopt_optimizer.h"
#include "quadtune/optimizers/observers.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/optimizers/test_functions.h"
#include "tests/error_of.h"

namespace quadtune {
namespace {

const std::vector<std::string> kAlgorithms = {
    "LN_BOBYQA",  "LN_COBYLA", "LN_NELDERMEAD", "LN_SBPLX",    "LN_NEWUOA_BOUND",     "LN_PRAXIS",
    "GN_CRS2_LM", "GN_ISRES",  "GN_ESCH",       "GN_DIRECT_L", "G_MLSL_LDS+LN_BOBYQA"};
// NLopt's own randomness: these differ between seeds even from a fixed start. (The Sobol points
// of G_MLSL_LDS are not random: its run depends on the seed through the random start only.)
const std::vector<std::string> kStochastic = {"GN_CRS2_LM", "GN_ISRES", "GN_ESCH",
                                              "G_MLSL+LN_BOBYQA"};

Optimizer make(const std::string& algorithm, std::vector<OptionAssignment> options = {}) {
  return builtin_optimizers().make("nlopt:" + algorithm, options);
}

using quadtune::testing::error_of;

// Counts every objective and gradient call, and whether any point left the box.
struct Watched {
  Problem problem;
  std::shared_ptr<std::size_t> calls = std::make_shared<std::size_t>(0);
  std::shared_ptr<bool> outside = std::make_shared<bool>(false);

  explicit Watched(Problem base) : problem(std::move(base)) {
    auto objective = problem.objective;
    auto gradient = problem.gradient;
    auto calls_ = calls;
    auto outside_ = outside;
    const auto lower = problem.lower, upper = problem.upper;
    auto check = [=](std::span<const double> x) {
      ++*calls_;
      for (std::size_t i = 0; i < x.size(); ++i)
        if (x[i] < lower[i] || x[i] > upper[i]) *outside_ = true;
    };
    problem.objective = [=](std::span<const double> x) {
      check(x);
      return objective(x);
    };
    problem.batch_objective = nullptr;
    if (gradient)
      problem.gradient = [=](std::span<const double> x, std::span<double> g) {
        check(x);
        return gradient(x, g);
      };
  }
};

TEST(Nlopt, BobyqaSolvesSphere10) {
  for (const char* start : {"centre", "random"}) {
    const Summary s = minimize(make("LN_BOBYQA", {{"start", start}}),
                               make_test_function("sphere:10"), {500, 1, {}});
    EXPECT_LT(s.best_f, 1e-8) << start;
    EXPECT_EQ(s.evaluations, 500u) << start;
  }
}

TEST(Nlopt, EveryListedAlgorithmKeepsItsBudgetAndTheBox) {
  for (const std::string& algorithm : kAlgorithms) {
    for (const char* problem : {"sphere:5", "rastrigin:5"}) {
      for (std::size_t budget : {1u, 9u, 400u}) {
        Watched watched(make_test_function(problem));
        const Summary s = minimize(make(algorithm), watched.problem, {budget, 3, {}});
        const std::string what = algorithm + " " + problem + " " + std::to_string(budget);
        EXPECT_LE(*watched.calls, budget) << what;
        EXPECT_EQ(s.evaluations, *watched.calls) << what;
        EXPECT_FALSE(*watched.outside) << what;
        EXPECT_EQ(s.termination, Termination::kBudgetExhausted) << what << ": " << s.message;
        if (s.termination == Termination::kBudgetExhausted) {
          EXPECT_EQ(s.evaluations, budget) << what;
        }
        EXPECT_EQ(s.best_f, make_test_function(problem).objective(s.best_x)) << what;
      }
    }
  }
}

TEST(Nlopt, StochasticAlgorithmsDependOnTheSeedOnly) {
  std::vector<std::string> algorithms = kStochastic;
  algorithms.push_back("G_MLSL_LDS+LN_BOBYQA");
  const Problem rastrigin = make_test_function("rastrigin:5");
  for (const std::string& algorithm : algorithms) {
    const Summary a = minimize(make(algorithm), rastrigin, {500, 7, {}});
    const Summary b = minimize(make(algorithm), rastrigin, {500, 7, {}});
    const Summary c = minimize(make(algorithm), rastrigin, {500, 8, {}});
    EXPECT_EQ(a.history, b.history) << algorithm;
    EXPECT_EQ(a.best_x, b.best_x) << algorithm;
    EXPECT_NE(a.history, c.history) << algorithm;
  }
  // From a fixed start too, the seed reaches NLopt's generator. Rastrigin in a box whose centre,
  // (-0.5, ...), is a local maximum (f = 101), so that what follows the start shows in the history.
  Problem shifted = make_test_function("rastrigin:5");
  for (double& u : shifted.upper) u = 4.12;
  for (const std::string& algorithm : kStochastic) {
    const Optimizer o = make(algorithm, {{"start", "centre"}, {"restarts", "false"}});
    const Summary d = minimize(o, shifted, {1000, 7, {}});
    const Summary e = minimize(o, shifted, {1000, 7, {}});
    const Summary f = minimize(o, shifted, {1000, 8, {}});
    EXPECT_EQ(d.history, e.history) << algorithm;
    EXPECT_NE(d.history, f.history) << algorithm;
  }
}

TEST(Nlopt, UnknownNamesListTheValidOnes) {
  for (const char* name : {"nlopt:LN_BOBYQ", "nlopt:", "nlopt:G_MLSL", "nlopt:LN_SBPLX+LN_BOBYQA",
                           "nlopt:G_MLSL+GN_ISRES", "nlopt:G_MLSL+XX", "nlopt:LD_LBFGS_NOCEDAL"}) {
    const std::string m = error_of([&] { builtin_optimizers().make(name); });
    EXPECT_NE(m.find("LN_BOBYQA"), std::string::npos) << name << ": " << m;
    EXPECT_NE(m.find("G_MLSL_LDS+<LOCAL>"), std::string::npos) << name << ": " << m;
  }
  EXPECT_NE(error_of([] { builtin_optimizers().make("nlopt:LN_NEWUOA"); }).find("LN_NEWUOA_BOUND"),
            std::string::npos);
  EXPECT_FALSE(builtin_optimizers().contains("nlopt:LN_BOBYQ"));
  EXPECT_TRUE(builtin_optimizers().contains("nlopt:G_MLSL+LN_SBPLX"));
  // The name is checked before the options.
  const std::string m = error_of([] {
    builtin_optimizers().make("nlopt:XX", std::vector<OptionAssignment>{{"start", "x"}});
  });
  EXPECT_NE(m.find("unknown NLopt algorithm"), std::string::npos) << m;
}

TEST(Nlopt, GradientAlgorithmsNeedAGradient) {
  Problem problem = make_test_function("rosenbrock:4");
  problem.gradient = nullptr;
  for (const char* algorithm : {"LD_LBFGS", "G_MLSL+LD_LBFGS", "GD_MLSL"}) {
    const Optimizer o = make(algorithm);
    const std::string reason = o.check(problem);
    EXPECT_NE(reason.find("gradient"), std::string::npos) << reason;
    EXPECT_NE(reason.find("LN_BOBYQA"), std::string::npos) << reason;  // lists derivative-free
    EXPECT_EQ(reason.find("LD_LBFGS,"), std::string::npos) << reason;  // and only those
    const std::string m = error_of([&] { minimize(o, problem, {100, 1, {}}); });
    EXPECT_NE(m.find("gradient"), std::string::npos) << m;
  }
  EXPECT_EQ(make("LN_BOBYQA").check(problem), "");
}

TEST(Nlopt, LbfgsUsesTheGradient) {
  Watched watched(make_test_function("rosenbrock:4"));
  const Summary s = minimize(make("LD_LBFGS"), watched.problem, {1000, 1, {}});
  EXPECT_GT(s.gradient_evaluations, 0u);
  EXPECT_LE(s.gradient_evaluations, s.evaluations);
  EXPECT_EQ(s.evaluations, 1000u);
  EXPECT_EQ(*watched.calls, 1000u);
  EXPECT_LT(s.best_f, 1e-12);
}

TEST(Nlopt, RestartsSpendTheBudget) {
  const Problem sphere = make_test_function("sphere:3");
  const Summary with = minimize(make("LN_BOBYQA"), sphere, {2000, 1, {}});
  EXPECT_GT(with.restarts, 0u);
  EXPECT_EQ(with.evaluations, 2000u);
  EXPECT_EQ(with.termination, Termination::kBudgetExhausted);

  const Summary without =
      minimize(make("LN_BOBYQA", {{"restarts", "false"}}), sphere, {2000, 1, {}});
  EXPECT_EQ(without.termination, Termination::kConverged) << without.message;
  EXPECT_LT(without.evaluations, 2000u);
  EXPECT_EQ(without.restarts, 0u);
  EXPECT_NE(without.message.find("TOL_REACHED"), std::string::npos) << without.message;
  // The first run is the same: the restarts only add to it.
  ASSERT_LE(without.history.size(), with.history.size());
  EXPECT_TRUE(std::equal(without.history.begin(), without.history.end(), with.history.begin()));
}

TEST(Nlopt, TargetObserverStopsCleanly) {
  for (const char* algorithm : {"LN_BOBYQA", "GN_CRS2_LM", "G_MLSL_LDS+LN_BOBYQA"}) {
    TargetObserver target(1e-3);
    const Summary s =
        minimize(make(algorithm), make_test_function("sphere:4"), {100000, 1, {&target}});
    EXPECT_EQ(s.termination, Termination::kStoppedByObserver) << algorithm << ": " << s.message;
    EXPECT_LE(s.best_f, 1e-3) << algorithm;
    EXPECT_LT(s.evaluations, 100000u) << algorithm;
    EXPECT_EQ(s.history.back().first, s.evaluations) << algorithm;  // stopped at that evaluation
  }
}

TEST(Nlopt, ProblemErrorsCrossNlopt) {
  Problem problem = make_test_function("sphere:3");
  auto objective = problem.objective;
  auto calls = std::make_shared<int>(0);
  problem.objective = [objective, calls](std::span<const double> x) {
    if (++*calls == 20) throw std::runtime_error("simulator broke");
    return objective(x);
  };
  problem.batch_objective = nullptr;
  const Summary s = minimize(make("LN_SBPLX"), problem, {500, 1, {}});
  EXPECT_EQ(s.termination, Termination::kFailed);
  EXPECT_EQ(s.message, "simulator broke");
  EXPECT_EQ(s.evaluations, 19u);
}

TEST(Nlopt, PopulationBelowDimensionIsRefusedForCrs) {
  const Optimizer crs = make("GN_CRS2_LM", {{"population", "4"}});
  EXPECT_NE(crs.check(make_test_function("sphere:5")).find("at least dimension + 1 = 6"),
            std::string::npos);
  EXPECT_EQ(crs.check(make_test_function("sphere:3")), "");
  const Summary s = minimize(crs, make_test_function("sphere:3"), {300, 1, {}});
  EXPECT_EQ(s.evaluations, 300u);
}

TEST(Nlopt, InitialStepAndPopulationAreUsed) {
  const Problem sphere = make_test_function("sphere:4");
  EXPECT_NE(minimize(make("LN_BOBYQA", {{"initial_step", "0.01"}}), sphere, {200, 1, {}}).history,
            minimize(make("LN_BOBYQA"), sphere, {200, 1, {}}).history);
  EXPECT_NE(minimize(make("GN_ESCH", {{"population", "10"}}), sphere, {200, 1, {}}).history,
            minimize(make("GN_ESCH"), sphere, {200, 1, {}}).history);
  EXPECT_EQ(make("LN_BOBYQA", {{"xtol_rel", "1e-4"}}).options()["xtol_rel"], 1e-4);
}

// Every name offered, not only the listed ones: the budget, the count and the box hold.
TEST(Nlopt, EveryOfferedAlgorithmKeepsItsBudgetAndTheBox) {
  for (std::string name : NloptOptimizer::algorithm_names()) {
    const auto p = name.find('[');  // an optional local optimizer: the default one
    if (p != std::string::npos) name = name.substr(0, p);
    const auto q = name.find("+<LOCAL>");  // a required one
    if (q != std::string::npos) name = name.substr(0, q) + "+LN_BOBYQA";
    for (const char* problem : {"sphere:4", "rastrigin:4", "rosenbrock:3"}) {
      for (std::size_t budget : {1u, 7u, 300u}) {
        Watched watched(make_test_function(problem));
        const Summary s = minimize(make(name), watched.problem, {budget, 3, {}});
        const std::string what = name + " " + problem + " " + std::to_string(budget);
        EXPECT_LE(*watched.calls, budget) << what;
        EXPECT_EQ(s.evaluations, *watched.calls) << what;
        EXPECT_FALSE(*watched.outside) << what;
        EXPECT_EQ(s.termination, Termination::kBudgetExhausted) << what << ": " << s.message;
      }
    }
  }
}

// Reproducible means independent of what the heap held before the run: glibc fills every
// allocation with a byte of our choice (M_PERTURB, as MALLOC_PERTURB_ does), and each offered
// algorithm must take the same points under two bytes. LD_TNEWTON_PRECOND(_RESTART) did not, so
// they are not offered (under ASan its own allocator fills memory and this checks nothing more).
TEST(Nlopt, EveryOfferedAlgorithmIgnoresTheHeapsContents) {
  const auto run_with_heap_byte = [](const std::string& name, int byte) {
    mallopt(M_PERTURB, byte);
    const Summary s = minimize(make(name), make_test_function("rastrigin:4"), {300, 3, {}});
    mallopt(M_PERTURB, 0);
    return std::make_tuple(s.best_x, s.message, s.evaluations, s.restarts, s.history);
  };
  for (std::string name : NloptOptimizer::algorithm_names()) {
    const auto p = name.find('[');
    if (p != std::string::npos) name = name.substr(0, p);
    const auto q = name.find("+<LOCAL>");
    if (q != std::string::npos) name = name.substr(0, q) + "+LN_BOBYQA";
    const auto plain = run_with_heap_byte(name, 0);
    for (int byte : {0x01, 0x5a, 0xa5, 0xfe})
      EXPECT_EQ(run_with_heap_byte(name, byte), plain) << name << ", heap byte " << byte;
  }
  EXPECT_NE(error_of([] {
              builtin_optimizers().make("nlopt:LD_TNEWTON_PRECOND");
            }).find("reads uninitialised memory"),
            std::string::npos);
}

// PRAXIS is unconstrained: NLopt answers its steps outside the box with +infinity, without
// evaluating, but counts them. The run goes on until the Context's budget is spent.
TEST(Nlopt, PraxisSpendsTheWholeBudgetWhenItStepsOutside) {
  Problem corner = make_test_function("sphere:3");
  for (double& l : corner.lower) l = 1.0;  // the optimum is the corner (1, 1, 1)
  for (double& u : corner.upper) u = 2.0;
  Watched watched(corner);
  const Summary s = minimize(make("LN_PRAXIS"), watched.problem, {2000, 1, {}});
  EXPECT_EQ(s.termination, Termination::kBudgetExhausted) << s.message;
  EXPECT_EQ(s.evaluations, 2000u);
  EXPECT_EQ(*watched.calls, 2000u);
  EXPECT_FALSE(*watched.outside);
  EXPECT_LT(s.best_f, 3.01);  // f(1, 1, 1) = 3; the walls slow PRAXIS down
}

TEST(Nlopt, NonFiniteGradientFailsWithWhere) {
  Problem problem = make_test_function("sphere:3");
  auto gradient = problem.gradient;
  problem.gradient = [gradient](std::span<const double> x, std::span<double> g) {
    const double f = gradient(x, g);
    g[1] = std::numeric_limits<double>::quiet_NaN();
    return f;
  };
  const Summary s = minimize(make("LD_LBFGS"), problem, {100, 1, {}});
  EXPECT_EQ(s.termination, Termination::kFailed);
  EXPECT_EQ(s.message, "the gradient of sphere:3 is not finite at evaluation 1");
  EXPECT_EQ(s.evaluations, 1u);
}

// Runs on threads give what they give alone. With this NLopt's thread-local generator the runs
// are not serialised, so this checks that nothing else in NLopt is shared between them.
TEST(Nlopt, ConcurrentRunsMatchSequentialOnes) {
  const Problem problem = make_test_function("rastrigin:5");
  const Optimizer crs = make("GN_CRS2_LM");
  std::vector<Summary> alone, threaded(4);
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
    alone.push_back(minimize(crs, problem, {3000, seed, {}}));
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < 4; ++i)
    threads.emplace_back([&, i] { threaded[i] = minimize(crs, problem, {3000, i + 1, {}}); });
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(threaded[i].history, alone[i].history) << i;
    EXPECT_EQ(threaded[i].best_x, alone[i].best_x) << i;
  }
}

}  // namespace
}  // namespace quadtune
