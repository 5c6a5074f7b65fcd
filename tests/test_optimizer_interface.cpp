// The optimizer interface: the budgeted context, minimize(), observers, options reflection, the
// registry, the generator and the test functions.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "quadtune/optimizers/minimize.h"
#include "quadtune/optimizers/observers.h"
#include "quadtune/optimizers/options.h"
#include "quadtune/optimizers/random_search.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/optimizers/test_functions.h"

namespace quadtune {
namespace {

Problem counting_sphere(std::size_t n, std::size_t* calls) {
  Problem p = make_test_function("sphere:" + std::to_string(n));
  auto objective = p.objective;
  p.objective = [objective, calls](std::span<const double> x) {
    ++*calls;
    return objective(x);
  };
  return p;
}

TEST(Context, BatchBeyondTheBudgetEvaluatesOnlyWhatFitsThenStops) {
  std::size_t calls = 0;
  const Problem p = counting_sphere(2, &calls);
  Context context(p, 5, 1, {});
  const std::vector<double> points = {3, 0, 2, 0, 1, 0, 4, 0, 0.5, 0, 0.1, 0, 0.2, 0};
  std::vector<double> values(7, -1.0);
  context.evaluate(PointSet{std::span<const double>(points).first(4), 2},
                   std::span<double>(values).first(2));
  EXPECT_EQ(context.evaluations(), 2u);
  EXPECT_THROW(context.evaluate(PointSet{std::span<const double>(points).subspan(4), 2},
                                std::span<double>(values).subspan(2)),
               BudgetExhausted);
  EXPECT_EQ(calls, 5u);
  EXPECT_EQ(context.evaluations(), 5u);
  EXPECT_EQ(context.best_f(), 0.25);  // (0.5, 0) was the fifth and last point that fit
  EXPECT_EQ(context.best_x(), (std::vector<double>{0.5, 0}));
  EXPECT_EQ(values[6], -1.0);  // never evaluated
  EXPECT_THROW(context.evaluate(std::vector<double>{0, 0}), BudgetExhausted);
  EXPECT_EQ(calls, 5u);
  Summary s;
  context.fill(s);
  // History: an entry at every improvement, with the evaluation count when it happened.
  const std::vector<HistoryPoint> expected = {{1, 9.0}, {2, 4.0}, {3, 1.0}, {5, 0.25}};
  EXPECT_EQ(s.history, expected);
}

TEST(Context, NanObjectiveIsRecordedAsInfinity) {
  Problem p = make_test_function("sphere:1");
  p.objective = [](std::span<const double>) { return std::nan(""); };
  Context context(p, 3, 1, {});
  EXPECT_EQ(context.evaluate(std::vector<double>{1.0}), std::numeric_limits<double>::infinity());
}

TEST(Context, StartIsTheProblemsOrTheBoxCentre) {
  const Problem rosenbrock = make_test_function("rosenbrock:4");
  EXPECT_EQ(Context(rosenbrock, 1, 1, {}).start(), (std::vector<double>{-1.2, 1, -1.2, 1}));
  const Problem ackley = make_test_function("ackley:2");
  EXPECT_EQ(Context(ackley, 1, 1, {}).start(), (std::vector<double>{0.0, 0.0}));
}

// An algorithm that fails after a few evaluations.
struct FailingAlgorithm {
  static constexpr const char* kName = "failing";
  static constexpr const char* kDescription = "throws after three evaluations";
  struct Options {
    template <class V>
    void visit(V&) {}
    std::string validate() const { return ""; }
  };
  explicit FailingAlgorithm(const Options& o) : options_(o) {}
  const Options& options() const { return options_; }
  Outcome run(Context& context) const {
    for (double v : {3.0, 1.0, 2.0}) context.evaluate(std::vector<double>{v});
    throw std::runtime_error("numerical breakdown");
  }
  Options options_;
};

TEST(Minimize, AFailingAlgorithmStillReturnsItsBestPoint) {
  const Summary s =
      minimize(Optimizer(FailingAlgorithm({})), make_test_function("sphere:1"), {100, 1, {}});
  EXPECT_EQ(s.termination, Termination::kFailed);
  EXPECT_EQ(s.message, "numerical breakdown");
  EXPECT_EQ(s.evaluations, 3u);
  EXPECT_EQ(s.best_x, std::vector<double>{1.0});
  EXPECT_EQ(s.best_f, 1.0);
}

TEST(Minimize, RejectsAnInvalidProblem) {
  Problem p = make_test_function("sphere:2");
  p.upper[1] = p.lower[1];
  EXPECT_THROW(minimize(builtin_optimizers().make("random"), p, {10, 1, {}}),
               std::invalid_argument);
}

// An algorithm that needs a gradient.
struct NeedsGradient : FailingAlgorithm {
  using FailingAlgorithm::FailingAlgorithm;
  std::string check(const Problem& p) const { return p.has_gradient() ? "" : "needs a gradient"; }
};

TEST(Minimize, RefusesAProblemTheOptimizerCannotRun) {
  Problem p = make_test_function("sphere:2");
  p.gradient = nullptr;
  const Optimizer needs_gradient(NeedsGradient(FailingAlgorithm::Options{}), "needs-gradient");
  EXPECT_EQ(needs_gradient.check(p), "needs a gradient");
  EXPECT_THROW(minimize(needs_gradient, p, {10, 1, {}}), std::invalid_argument);
  EXPECT_EQ(needs_gradient.check(make_test_function("sphere:2")), "");
}

TEST(Minimize, RecordsSeedOptionsAndWallTime) {
  const Summary s = minimize(
      builtin_optimizers().make("random", std::vector<OptionAssignment>{{"batch_size", "7"}}),
      make_test_function("sphere:3"), {30, 99, {}});
  EXPECT_EQ(s.seed, 99u);
  EXPECT_EQ(s.options["batch_size"], 7);
  EXPECT_EQ(s.generations, 4u);  // 7 + 7 + 7 + 7, then 2 of the fifth batch
  EXPECT_GE(s.wall_seconds, 0.0);
  EXPECT_EQ(s.optimizer, "random");
  EXPECT_EQ(s.problem, "sphere:3");
}

TEST(Observers, TargetStopsTheRun) {
  TargetObserver target(20.0);
  const Summary s = minimize(builtin_optimizers().make("random"), make_test_function("sphere:3"),
                             {100000, 1, {&target}});
  EXPECT_EQ(s.termination, Termination::kStoppedByObserver);
  EXPECT_LE(s.best_f, 20.0);
  EXPECT_LT(s.evaluations, 1000u);
}

TEST(Observers, TimeLimitStopsTheRun) {
  TimeLimitObserver limit(0.0);
  const Summary s = minimize(builtin_optimizers().make("random"), make_test_function("sphere:3"),
                             {100000, 1, {&limit}});
  EXPECT_EQ(s.termination, Termination::kStoppedByObserver);
  EXPECT_LE(s.evaluations, 50u);  // the first batch
}

TEST(Observers, TraceRecorderSeesEveryEvaluationAndGeneration) {
  TraceRecorder trace;
  const Summary s = minimize(builtin_optimizers().make("random"), make_test_function("sphere:3"),
                             {120, 1, {&trace}});
  ASSERT_EQ(trace.values().size(), 120u);
  EXPECT_EQ(*std::min_element(trace.values().begin(), trace.values().end()), s.best_f);
  ASSERT_EQ(trace.generations().size(), 2u);  // two whole batches of 50; the third is cut short
  EXPECT_EQ(trace.generations()[1].evaluations, 100u);
}

TEST(Observers, ProgressBarDrawsNothingWhenNotATerminal) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  ProgressBar bar(file);
  minimize(builtin_optimizers().make("random"), make_test_function("sphere:2"), {200, 1, {&bar}});
  EXPECT_EQ(std::ftell(file), 0);
  std::fclose(file);
}

struct ExampleOptions {
  int count = 3;
  std::size_t size = 4;
  double rate = 0.5;
  bool flag = false;
  std::string mode = "fast";
  template <class V>
  void visit(V& v) {
    v("count", count, "an int");
    v("size", size, "a size");
    v("rate", rate, "a double");
    v("flag", flag, "a bool");
    v("mode", mode, "a string");
  }
};

TEST(Options, SetByNameAndListedInOrder) {
  ExampleOptions o;
  set_option(o, "count", "-7");
  set_option(o, "size", "12");
  set_option(o, "rate", "1e-3");
  set_option(o, "flag", "true");
  set_option(o, "mode", "slow");
  EXPECT_EQ(o.count, -7);
  EXPECT_EQ(o.size, 12u);
  EXPECT_EQ(o.rate, 1e-3);
  EXPECT_TRUE(o.flag);
  EXPECT_EQ(o.mode, "slow");
  EXPECT_EQ(options_to_json(o).dump(),
            R"({"count":-7,"size":12,"rate":0.001,"flag":true,"mode":"slow"})");
  const std::vector<OptionDoc> docs = option_docs(ExampleOptions{});
  ASSERT_EQ(docs.size(), 5u);
  EXPECT_EQ(docs[2].key, "rate");
  EXPECT_EQ(docs[2].default_value, "0.5");
}

TEST(Options, BadValuesAndUnknownKeysAreRejected) {
  ExampleOptions o;
  EXPECT_THROW(set_option(o, "count", "1.5"), std::invalid_argument);
  EXPECT_THROW(set_option(o, "size", "-1"), std::invalid_argument);
  EXPECT_THROW(set_option(o, "rate", "abc"), std::invalid_argument);
  EXPECT_THROW(set_option(o, "rate", "nan"), std::invalid_argument);
  EXPECT_THROW(set_option(o, "flag", "maybe"), std::invalid_argument);
  try {
    set_option(o, "colour", "red");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("valid: count, size, rate, flag, mode"),
              std::string::npos);
  }
}

TEST(Registry, UnknownNamesListTheValidOnes) {
  try {
    builtin_optimizers().make("simplex");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("random"), std::string::npos);
  }
  OptimizerRegistry registry = builtin_optimizers();
  EXPECT_THROW(registry.add<RandomSearch>(), std::invalid_argument);  // already there
}

TEST(Registry, FamiliesResolveByPrefix) {
  OptimizerRegistry registry;
  std::string seen;
  registry.add_family("demo:", {"demo:<X>", "a family", {}},
                      [&seen](std::string_view member, std::span<const OptionAssignment>) {
                        seen = std::string(member);
                        return Optimizer(RandomSearch({}), "demo:" + seen);
                      });
  EXPECT_EQ(registry.make("demo:ABC").name(), "demo:ABC");
  EXPECT_EQ(seen, "ABC");
}

TEST(Registry, QualifiedOptions) {
  const QualifiedOption o = parse_qualified_option("nlopt:G_MLSL_LDS+LN_BOBYQA.step=0.1");
  EXPECT_EQ(o.optimizer, "nlopt:G_MLSL_LDS+LN_BOBYQA");
  EXPECT_EQ(o.key, "step");
  EXPECT_EQ(o.value, "0.1");
  for (const char* bad : {"pso", "pso.population", "population=3", ".x=1", "pso.=1"})
    EXPECT_THROW(parse_qualified_option(bad), std::invalid_argument) << bad;
}

TEST(Random, ReproducibleAndWellDistributed) {
  Random a(7), b(7);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.uniform(), b.uniform());
  Random r(11);
  double sum = 0, sum_sq = 0, min_u = 1, max_u = 0;
  constexpr int kN = 200000;
  for (int i = 0; i < kN; ++i) {
    const double u = r.uniform();
    min_u = std::min(min_u, u);
    max_u = std::max(max_u, u);
    const double z = r.normal();
    sum += z;
    sum_sq += z * z;
  }
  EXPECT_GE(min_u, 0.0);
  EXPECT_LT(max_u, 1.0);
  EXPECT_NEAR(sum / kN, 0.0, 0.01);
  EXPECT_NEAR(sum_sq / kN, 1.0, 0.01);
  std::vector<int> counts(3, 0);
  for (int i = 0; i < 30000; ++i) ++counts[r.index(3)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

TEST(TestFunctions, KnownValues) {
  EXPECT_EQ(make_test_function("sphere:3").objective(std::vector<double>{1, 2, 3}), 14.0);
  EXPECT_EQ(make_test_function("rosenbrock:3").objective(std::vector<double>{1, 1, 1}), 0.0);
  EXPECT_NEAR(make_test_function("rosenbrock:2").objective(std::vector<double>{-1.2, 1}), 24.2,
              1e-12);
  EXPECT_NEAR(make_test_function("rastrigin:2").objective(std::vector<double>{1, 0}), 1.0, 1e-12);
  EXPECT_NEAR(make_test_function("ackley:4").objective(std::vector<double>(4, 0.0)), 0.0, 1e-14);
  EXPECT_NEAR(make_test_function("ackley:1").objective(std::vector<double>{1.0}),
              -20 * std::exp(-0.2) + 20, 1e-12);
  const Problem r = make_test_function("rastrigin:7");
  EXPECT_EQ(r.dimension(), 7u);
  EXPECT_EQ(r.lower[0], -5.12);
  EXPECT_FALSE(r.has_residuals());
}

TEST(TestFunctions, ResidualFormsSumToTheObjective) {
  Random random(3);
  for (const char* name : {"sphere:6", "rosenbrock:5"}) {
    const Problem p = make_test_function(name);
    ASSERT_TRUE(p.has_residuals()) << name;
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> x(p.dimension());
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = random.uniform(p.lower[i], p.upper[i]);
      std::vector<double> residuals(p.residual_count);
      double f = 0;
      ASSERT_TRUE(p.residuals(x, residuals, f));
      const double sum =
          std::inner_product(residuals.begin(), residuals.end(), residuals.begin(), 0.0);
      EXPECT_NEAR(sum, p.objective(x), 1e-12 * std::max(1.0, sum)) << name;
      EXPECT_EQ(f, p.objective(x));
    }
  }
}

TEST(TestFunctions, BadNamesAreRejected) {
  for (const char* bad : {"sphere", "sphere:", "sphere:0", "sphere:-2", "sphere:2.5", "sphere:1001",
                          "rosenbrock:1", "cube:3", "sphere:3x"})
    EXPECT_THROW(make_test_function(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace quadtune

namespace quadtune {
namespace {

// Central differences of f along coordinate i.
double central_difference(const Problem& p, std::vector<double> x, std::size_t i, double h) {
  x[i] += h;
  const double up = p.objective(x);
  x[i] -= 2 * h;
  return (up - p.objective(x)) / (2 * h);
}

TEST(TestFunctions, GradientsMatchFiniteDifferences) {
  Random random(5);
  for (const char* name : {"sphere:4", "rosenbrock:4", "rastrigin:3", "ackley:5"}) {
    const Problem p = make_test_function(name);
    ASSERT_TRUE(p.has_gradient()) << name;
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<double> x(p.dimension());
      for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = random.uniform(0.5 * p.lower[i], 0.5 * p.upper[i]);
      std::vector<double> g(p.dimension());
      EXPECT_EQ(p.gradient(x, g), p.objective(x)) << name;
      for (std::size_t i = 0; i < x.size(); ++i) {
        const double fd = central_difference(p, x, i, 1e-6);
        EXPECT_NEAR(g[i], fd, 1e-5 * std::max(1.0, std::abs(fd))) << name << " coordinate " << i;
      }
    }
  }
}

TEST(TestFunctions, ResidualJacobiansMatchFiniteDifferences) {
  Random random(6);
  for (const char* name : {"sphere:3", "rosenbrock:4"}) {
    const Problem p = make_test_function(name);
    ASSERT_TRUE(p.has_residual_jacobian()) << name;
    const std::size_t n = p.dimension(), m = p.residual_count;
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = random.uniform(-2.0, 2.0);
    std::vector<double> r(m), jacobian(m * n), up(m), down(m);
    double f = 0;
    ASSERT_TRUE(p.residual_jacobian(x, r, jacobian, f));
    EXPECT_EQ(f, p.objective(x));
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<double> xp = x, xm = x;
      xp[j] += 1e-6;
      xm[j] -= 1e-6;
      p.residuals(xp, up, f);
      p.residuals(xm, down, f);
      for (std::size_t i = 0; i < m; ++i)
        EXPECT_NEAR(jacobian[i * n + j], (up[i] - down[i]) / 2e-6, 1e-6)
            << name << " " << i << "," << j;
    }
  }
}

}  // namespace
}  // namespace quadtune
