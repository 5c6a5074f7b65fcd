// `robust:step` (docs/model.md section 10): the mean J over the 16 training variants, on the
// scalar, batch and derivative paths and through the optimizers; and `quadtune variants`, whose
// printed settings fly each variant alone with `quadtune simulate` to the same J.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/campaign/tuning_run.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/problems/quadrotor_batch.h"
#include "quadtune/problems/robust_problem.h"
#include "quadtune/problems/variants.h"
#include "tests/cli_runner.h"
#ifdef QUADTUNE_HAVE_CERES
#include "quadtune/problems/quadrotor_derivatives.h"
#endif

namespace quadtune {
namespace {

using testing::run_quadtune_cli;

const QuadrotorTuningProblem& robust_step() {
  static const QuadrotorTuningProblem problem = make_quadrotor_problem("robust:step");
  return problem;
}

// Variant i of `set` flown alone as the problem `step` under its settings.
QuadrotorTuningProblem variant_problem(const VariantSet& set, std::size_t i) {
  return make_quadrotor_problem("step", apply_variant(ModelSettings{}, set.variants[i]));
}

// The mean over the training variants, each flown as its own `step` problem.
double mean_over_training_variants(std::span<const double> x) {
  double sum = 0.0;
  for (std::size_t i = 0; i < training_set().variants.size(); ++i)
    sum += variant_problem(training_set(), i)(x);
  return sum / static_cast<double>(training_set().variants.size());
}

TEST(RobustStep, HasTheStepBoxAndOneFlightPerTrainingVariant) {
  const QuadrotorTuningProblem& robust = robust_step();
  const QuadrotorTuningProblem step = make_quadrotor_problem("step");
  EXPECT_EQ(robust.dimension(), 12u);
  EXPECT_EQ(robust.lower_bounds(), step.lower_bounds());
  EXPECT_EQ(robust.upper_bounds(), step.upper_bounds());
  ASSERT_EQ(robust.flights().size(), 16u);
  for (std::size_t i = 0; i < 16; ++i)
    EXPECT_EQ(to_json(robust.flights()[i]),
              to_json(apply_variant(ModelSettings{}, training_set().variants[i])));
  EXPECT_EQ(step.flights().size(), 1u);
  // The nominal settings stay the problem's own (the held-out test applies variants to them).
  EXPECT_EQ(to_json(robust.settings()), to_json(ModelSettings{}));
}

// The fitness is the mean J over the 16 variants, a diverged variant with its penalty in it.
TEST(RobustStep, FitnessIsTheMeanOverTheTrainingVariants) {
  const QuadrotorTuningProblem& robust = robust_step();
  const std::vector<double> x = robust.paper_point();
  const std::vector<double> j = robust.flight_fitness(x);
  ASSERT_EQ(j.size(), 16u);
  // The variants fly side by side in lanes (problems/variant_batch.h): each lane's J is its
  // variant's scalar flight's, bit for bit (one arithmetic, plant/sincos.h).
  for (std::size_t i = 0; i < j.size(); ++i)
    EXPECT_EQ(j[i], variant_problem(training_set(), i)(x)) << i;
  EXPECT_EQ(robust(x), mean_fitness(j));
  EXPECT_EQ(robust(x), mean_over_training_variants(x));
  // Not the nominal J: the variants fly another loop.
  EXPECT_GT(std::abs(robust(x) - make_quadrotor_problem("step")(x)), 1e-3);
  // A stiffer, less damped attitude loop diverges on some variants (measured: 1 of 16), which
  // count with their section 7 penalty and dominate the mean.
  std::vector<double> stiff = x;
  stiff[6] = 12.0;  // Kp_phitheta
  stiff[8] = 1.2;   // Kd_phitheta
  const std::vector<double> js = robust.flight_fitness(stiff);
  std::size_t diverged = 0;
  for (std::size_t i = 0; i < js.size(); ++i) {
    const SimulationResult<double> run = robust.simulate(stiff, i);
    diverged += run.diverged;
    if (run.diverged) {
      EXPECT_EQ(js[i], 1e3 + (run.duration - run.failure_time) / run.duration) << i;
    }
  }
  EXPECT_GE(diverged, 1u);
  EXPECT_LT(diverged, 16u);
  EXPECT_EQ(robust(stiff), mean_over_training_variants(stiff));
  EXPECT_GT(robust(stiff), 1e3 * static_cast<double>(diverged) / 16.0);
}

// The batch objective (the candidates in lanes, one pass per variant) against the scalar path.
TEST(RobustStep, BatchMatchesScalar) {
  const QuadrotorTuningProblem& robust = robust_step();
  std::vector<double> coordinates = robust.paper_point();
  std::vector<double> diverging = robust.paper_point();
  diverging[6] = -5.0;  // a negative attitude Kp diverges on every variant
  coordinates.insert(coordinates.end(), diverging.begin(), diverging.end());
  const std::vector<double> other = {10, 1, 8, 20, 2, 10, 9, 0.5, 3, 5, 3, 1};
  coordinates.insert(coordinates.end(), other.begin(), other.end());
  const PointSet points{coordinates, 12};
  std::vector<double> values(points.size(), std::numeric_limits<double>::quiet_NaN());
  evaluate_quadrotor_batch(robust, points, values);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double scalar = robust(points[i]);
    EXPECT_EQ(values[i], scalar) << "point " << i << ": batch " << values[i] << ", scalar "
                                 << scalar;
  }
  EXPECT_GT(values[1], 1e3);  // the diverging point
  EXPECT_LT(values[0], 1e3);
}

// The residuals: each variant's `step` residuals, stacked, times 1/sqrt(16); so their sum of
// squares is the variants' mean of sum_loops J_loop^2, the least-squares surrogate.
TEST(RobustStep, ResidualsStackTheVariantsScaledByOneOverSqrt16) {
  const QuadrotorTuningProblem& robust = robust_step();
  const std::vector<double> x = robust.paper_point();
  const QuadrotorTuningProblem first = variant_problem(training_set(), 0);
  ASSERT_EQ(robust.residual_count(), 16 * first.residual_count());
  ASSERT_EQ(robust.residual_groups().size(), 16 * first.residual_groups().size());
  std::vector<double> r(robust.residual_count());
  double objective = 0.0;
  ASSERT_TRUE(robust.residuals(x, r, objective));
  EXPECT_EQ(objective, robust(x));  // scalar flights against the lanes
  std::vector<double> r0(first.residual_count());
  double j0 = 0.0;
  ASSERT_TRUE(first.residuals(x, r0, j0));
  for (std::size_t i = 0; i < r0.size(); i += 997) EXPECT_EQ(r[i], 0.25 * r0[i]) << i;
  double squares = 0.0, surrogate = 0.0;
  for (double v : r) squares += v * v;
  for (std::size_t i = 0; i < 16; ++i) {
    const SimulationResult<double> run = robust.simulate(x, i);
    for (int loop : robust.definition().fitness_loops)
      surrogate +=
          run.rmse[static_cast<std::size_t>(loop)] * run.rmse[static_cast<std::size_t>(loop)];
  }
  EXPECT_NEAR(squares, surrogate / 16.0, 1e-10 * squares);
}

// A run's best_f re-simulates to the mean over the 16 training variants, each flown as its own
// `step` problem with apply_variant, exactly: for an optimizer that evaluates one point at a time
// and for one that evaluates generations in the lanes (one arithmetic, plant/sincos.h).
TEST(RobustStep, BestFOfARunIsTheMeanOverTheTrainingVariants) {
  std::vector<std::string> runs = {"random"};
#ifdef QUADTUNE_HAVE_NLOPT
  runs.emplace_back("nlopt:LN_SBPLX");
#endif
  for (const std::string& name : runs) {
    const TuningRun run = run_tuning(builtin_optimizers().make(name), "robust:step", {}, 8, 3);
    ASSERT_EQ(run.summary.best_x.size(), 12u) << name;
    EXPECT_EQ(run.summary.evaluations, 8u) << name;
    EXPECT_EQ(run.summary.best_f, mean_over_training_variants(run.summary.best_x)) << name;
    EXPECT_LT(run.summary.best_f, 1e3) << name;
    EXPECT_EQ(run.extras.best_gains, run.summary.best_x) << name;
    EXPECT_EQ(run.extras.generalisation.size(), 3u) << name;
  }
}

#ifdef QUADTUNE_HAVE_CERES
// The Jacobian's residuals are the residual form's, and the gradient is the mean of the variants'.
TEST(RobustStep, DerivativesAreTheMeanOverTheVariants) {
  const QuadrotorTuningProblem& robust = robust_step();
  const std::vector<double> x = robust.paper_point();
  std::vector<double> r(robust.residual_count()), plain(robust.residual_count());
  std::vector<double> jacobian(robust.residual_count() * 12);
  double f = 0.0, g = 0.0;
  ASSERT_TRUE(quadrotor_residual_jacobian(robust, x, r, jacobian, f));
  ASSERT_TRUE(robust.residuals(x, plain, g));
  // A Jet's value takes ceres's f * (1 / g) where the double path divides (the note in
  // problems/quadrotor_derivative_kernels.h): the last bits may differ.
  EXPECT_NEAR(f, g, 1e-13 * g);
  for (std::size_t i = 0; i < r.size(); i += 991) EXPECT_NEAR(r[i], plain[i], 1e-13) << i;
  std::vector<double> gradient(12);
  EXPECT_NEAR(quadrotor_gradient(robust, x, gradient), robust(x), 1e-13 * robust(x));
  std::vector<double> mean(12, 0.0), one(12);
  for (std::size_t i = 0; i < 16; ++i) {
    quadrotor_gradient(variant_problem(training_set(), i), x, one);
    for (std::size_t k = 0; k < 12; ++k) mean[k] += one[k] / 16.0;
  }
  for (std::size_t k = 0; k < 12; ++k)
    EXPECT_NEAR(gradient[k], mean[k], 1e-10 * (std::abs(mean[k]) + 1e-3)) << k;
}

// Every optimizer that runs on `step` runs on robust:step, the least-squares ones included.
TEST(RobustStep, CeresAndCeresAutodiffRun) {
  for (const auto& [name, budget] :
       std::vector<std::pair<std::string, std::size_t>>{{"ceres", 30}, {"ceres-autodiff", 4}}) {
    const TuningRun run = run_tuning(builtin_optimizers().make(name), "robust:step", {}, budget, 1);
    ASSERT_FALSE(run.summary.history.empty()) << name;
    EXPECT_TRUE(std::isfinite(run.summary.best_f)) << name;
    EXPECT_LE(run.summary.evaluations, budget) << name;
    EXPECT_LT(run.summary.best_f, run.summary.history.front().second) << name;
    EXPECT_LE(std::abs(run.summary.best_f - robust_step()(run.summary.best_x)),
              1e-12 * run.summary.best_f)
        << name;
  }
}
#endif

// ---- `quadtune variants` ----

// The output of `quadtune variants ARGS --json`, its keys in their printed order.
nlohmann::ordered_json variants_json(const std::string& args) {
  const testing::CliRun r = run_quadtune_cli("variants " + args + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::ordered_json::parse(r.out);
}

// `quadtune simulate` of variant v (from `variants --json`) on step at the paper's gains.
double simulated_j(const nlohmann::ordered_json& variant) {
  std::string args = "simulate --scenario step --json";
  for (const auto& [name, value] : variant["settings"].items())
    args += " --set " + name + "=" + value.get<std::string>();
  const testing::CliRun r = run_quadtune_cli(args);
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out)["J"].get<double>();
}

TEST(VariantsCommand, EachVariantFlownAloneGivesTheProblemsPerVariantJ) {
  const nlohmann::ordered_json training = variants_json("robust:step");
  EXPECT_EQ(training["problem"], "robust:step");
  EXPECT_EQ(training["set"], "training");
  EXPECT_EQ(training["distribution"], "flight");
  EXPECT_EQ(training["set_seed"], 1);
  ASSERT_EQ(training["variants"].size(), 16u);
  const std::vector<double> j = robust_step().flight_fitness(robust_step().paper_point());
  for (std::size_t i : {0u, 6u, 15u}) {
    EXPECT_EQ(training["variants"][i]["index"], i);
    EXPECT_NEAR(simulated_j(training["variants"][i]), j[i], 1e-12 * j[i]) << "variant " << i;
  }
  // A test-set variant flies as the held-out check flies it.
  const nlohmann::ordered_json test = variants_json("robust:step --test");
  ASSERT_EQ(test["variants"].size(), 32u);
  const QuadrotorTuningProblem alone = variant_problem(test_set(), 21);
  EXPECT_EQ(simulated_j(test["variants"][21]), alone(alone.paper_point()));
}

// The text form: one line per variant, its --set arguments to copy, the same as --json's.
TEST(VariantsCommand, TextGivesTheSetArgumentsOfEachVariant) {
  const testing::CliRun r = run_quadtune_cli("variants robust:step");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::ordered_json json = variants_json("robust:step");
  for (std::size_t i = 0; i < 16; ++i) {
    // The index right-aligned in two columns, two spaces, then the arguments.
    std::string line(i < 10 ? 1 : 0, ' ');
    line += std::to_string(i);
    line += ' ';
    for (const auto& [name, value] : json["variants"][i]["settings"].items())
      line += " --set " + name + "=" + value.get<std::string>();
    EXPECT_NE(r.out.find("\n" + line + "\n"), std::string::npos) << line;
  }
}

// Deterministic: the same output from two processes; and the two sets share no disturbance_seed.
TEST(VariantsCommand, SetsAreDeterministicAndDisjoint) {
  for (const char* args : {"variants robust:step --json", "variants robust:step --test --json"}) {
    const testing::CliRun a = run_quadtune_cli(args), b = run_quadtune_cli(args);
    EXPECT_EQ(a.status, 0);
    EXPECT_EQ(a.out, b.out) << args;
  }
  std::set<std::string> seeds;
  for (const char* args : {"robust:step", "robust:step --test"}) {
    const nlohmann::ordered_json set = variants_json(args);
    for (const nlohmann::ordered_json& v : set["variants"])
      EXPECT_TRUE(seeds.insert(v["settings"]["disturbance_seed"].get<std::string>()).second);
  }
  EXPECT_EQ(seeds.size(), 48u);
  // Any quadrotor problem's held-out test set is the same one.
  EXPECT_EQ(variants_json("step --test")["variants"],
            variants_json("robust:step --test")["variants"]);
}

TEST(VariantsCommand, BadInputExitsTwoWithOneLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"variants hover", "unknown problem 'hover'"},
      {"variants step", "has no training variants"},
      {"variants sphere:3 --test", "unknown problem 'sphere:3'"},
      {"variants", "problem"},
      {"variants robust:step --turbo", "--turbo"},
      {"variants robust:step extra", "extra"},
  };
  for (const auto& [args, message] : cases) {
    const testing::CliRun r = run_quadtune_cli(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
}

}  // namespace
}  // namespace quadtune
