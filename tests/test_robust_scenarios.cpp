// docs/model.md section 11: the training flight `climb` and the robust problems over several
// scenarios, `robust:S1+S2+...`, whose fitness is the mean J over the 16 training variants on each
// listed scenario, on the scalar, batch, residual and derivative paths; `robust:step` is the
// one-scenario case and flies as it did before there were others.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/campaign/tuning_run.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/plant/reference_table_cache.h"
#include "quadtune/problems/fitness.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/problems/quadrotor_batch.h"
#include "quadtune/problems/quadrotor_simulation.h"
#include "quadtune/problems/robust_problem.h"
#include "quadtune/problems/variants.h"
#include "tests/cli_runner.h"
#ifdef QUADTUNE_HAVE_CERES
#include "quadtune/problems/quadrotor_derivatives.h"
#endif

namespace quadtune {
namespace {

using testing::run_quadtune_cli;

const QuadrotorTuningProblem& step_climb() {
  static const QuadrotorTuningProblem problem = make_quadrotor_problem("robust:step+climb");
  return problem;
}

// J of training variant i flown alone on `scenario` (its own settings, the scenario's table).
double variant_alone(const std::string& scenario, std::size_t i, std::span<const double> x) {
  const ModelSettings settings = apply_variant(ModelSettings{}, training_set().variants[i]);
  const auto table = shared_reference_table(scenario, settings.plant.prefilter, settings.plant.dt);
  const QuadrotorTuningProblem step = make_quadrotor_problem("step");
  return fitness(simulate_quadrotor(settings, *table, step.loop_gains(x)), kJointFitnessLoops,
                 settings.divergence_penalty, settings.effort_weight);
}

TEST(RobustScenarios, StepClimbFliesEveryTrainingVariantOnEachScenarioInOrder) {
  const QuadrotorTuningProblem& p = step_climb();
  EXPECT_EQ(p.definition().scenarios, (std::vector<std::string>{"step", "climb"}));
  EXPECT_EQ(p.dimension(), 12u);
  EXPECT_EQ(p.upper_bounds(), make_quadrotor_problem("step").upper_bounds());
  ASSERT_EQ(p.flights().size(), 32u);
  for (std::size_t f = 0; f < 32; ++f) {
    EXPECT_EQ(to_json(p.flights()[f]),
              to_json(apply_variant(ModelSettings{}, training_set().variants[f % 16])))
        << f;
    EXPECT_EQ(p.flight_table(f).steps(), 10000) << f;  // both flights are 10 s
  }
  EXPECT_EQ(&p.flight_table(0), &p.reference_table());
  EXPECT_NE(&p.flight_table(16), &p.flight_table(15));
}

// The mean over the 32 flights, each its variant's scalar flight on its scenario, bit for bit;
// the step half is robust:step's.
TEST(RobustScenarios, FitnessIsTheMeanOverVariantsAndScenarios) {
  const QuadrotorTuningProblem& p = step_climb();
  const QuadrotorTuningProblem robust_step = make_quadrotor_problem("robust:step");
  std::vector<double> x = p.paper_point();
  x[0] = 12.0;  // Kp_xy: the paper's gains fail 6 of the 32 flights, these 3
  const std::vector<double> j = p.flight_fitness(x);
  ASSERT_EQ(j.size(), 32u);
  const std::vector<double> step_half = robust_step.flight_fitness(x);
  for (std::size_t i = 0; i < 16; ++i) {
    EXPECT_EQ(j[i], step_half[i]) << i;
    EXPECT_EQ(j[i], variant_alone("step", i, x)) << i;
    EXPECT_EQ(j[16 + i], variant_alone("climb", i, x)) << i;
  }
  EXPECT_EQ(p(x), mean_fitness(j));
  // climb is another flight: its J differ from step's.
  EXPECT_GT(std::abs(mean_fitness(std::span<const double>(j).subspan(16)) - robust_step(x)), 1e-3);
}

// The paper's gains diverge on some climbs (the hazard the section is about), and those flights
// count with their section 7 penalty.
TEST(RobustScenarios, ADivergedClimbCountsWithItsPenalty) {
  const QuadrotorTuningProblem& p = step_climb();
  const std::vector<double> x = p.paper_point();
  const std::vector<double> j = p.flight_fitness(x);
  std::size_t diverged = 0;
  for (std::size_t f = 0; f < 32; ++f) {
    const SimulationResult<double> run = p.simulate(x, f);
    if (!run.diverged) continue;
    ++diverged;
    EXPECT_EQ(j[f], 1e3 + (run.duration - run.failure_time) / run.duration) << f;
    EXPECT_GE(f, 16u) << "the paper's gains fail no step variant";
  }
  EXPECT_GE(diverged, 1u);
  EXPECT_GT(p(x), 1e3 * static_cast<double>(diverged) / 32.0);
}

TEST(RobustScenarios, BatchMatchesScalarBitForBit) {
  const QuadrotorTuningProblem& p = step_climb();
  std::vector<double> coordinates = p.paper_point();
  std::vector<double> diverging = p.paper_point();
  diverging[6] = -5.0;  // a negative attitude Kp diverges on every flight
  const std::vector<double> other = {10, 1, 8, 20, 2, 10, 9, 0.5, 3, 5, 3, 1};
  coordinates.insert(coordinates.end(), diverging.begin(), diverging.end());
  coordinates.insert(coordinates.end(), other.begin(), other.end());
  const PointSet points{coordinates, 12};
  std::vector<double> values(points.size(), std::numeric_limits<double>::quiet_NaN());
  evaluate_quadrotor_batch(p, points, values);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(values[i], p(points[i])) << i;
  EXPECT_GT(values[1], 1e3);
}

// Each flight's residuals one after another, scaled by 1/sqrt(32): their sum of squares is the
// flights' mean of sum_loops J_loop^2, and the objective is the fitness.
TEST(RobustScenarios, ResidualsStackEveryFlight) {
  const QuadrotorTuningProblem& p = step_climb();
  // Softer position, altitude and attitude loops than the paper's: no flight diverges.
  const std::vector<double> x = {5, 0.2, 5, 10, 1.0, 8, 6, 0.1, 2.0, 5.06, 6.07, 0.8};
  const std::size_t per_flight = 4 * 10000;
  ASSERT_EQ(p.residual_count(), 32 * per_flight);
  EXPECT_EQ(p.flight_residual_offset(16), 16 * per_flight);
  EXPECT_EQ(p.flight_residual_count(31), per_flight);
  EXPECT_EQ(p.residual_groups(), std::vector<std::size_t>(32 * 4, 10000));
  std::vector<double> r(p.residual_count());
  double objective = 0.0;
  ASSERT_TRUE(p.residuals(x, r, objective)) << "a flight diverged";
  EXPECT_EQ(objective, p(x));
  double squares = 0.0, surrogate = 0.0;
  for (double v : r) squares += v * v;
  for (std::size_t f = 0; f < 32; ++f) {
    const SimulationResult<double> run = p.simulate(x, f);
    if (run.diverged) continue;
    for (int loop : p.definition().fitness_loops)
      surrogate +=
          run.rmse[static_cast<std::size_t>(loop)] * run.rmse[static_cast<std::size_t>(loop)];
  }
  EXPECT_NEAR(squares, surrogate / 32.0, 1e-10 * squares);
}

#ifdef QUADTUNE_HAVE_CERES
// The Jets fly every flight on its own scenario: the Jacobian's residuals are the residual form's.
TEST(RobustScenarios, JacobianResidualsAreTheResidualForm) {
  const QuadrotorTuningProblem& p = step_climb();
  std::vector<double> x = p.paper_point();
  x[0] = 12.0;
  std::vector<double> r(p.residual_count()), plain(p.residual_count());
  std::vector<double> jacobian(p.residual_count() * 12);
  double f = 0.0, g = 0.0;
  const bool valid = quadrotor_residual_jacobian(p, x, r, jacobian, f);
  EXPECT_EQ(valid, p.residuals(x, plain, g));
  EXPECT_NEAR(f, g, 1e-13 * g);
  for (std::size_t i = 0; i < r.size(); i += 997) EXPECT_NEAR(r[i], plain[i], 1e-13) << i;
  // The climb half is climb's own: a flight's residuals are nonzero past t = 5 s.
  EXPECT_NE(r[p.flight_residual_offset(16) + 9000], 0.0);
}
#endif

// A run on robust:step+climb: exact budget, its best_f re-simulates to the mean over the 32
// flights, and the record carries the held-out test and the generalisation flights.
TEST(RobustScenarios, ARunRecordsTheMeanAndTheHeldOutTest) {
  const TuningRun run =
      run_tuning(builtin_optimizers().make("random"), "robust:step+climb", {}, 8, 3);
  EXPECT_EQ(run.summary.evaluations, 8u);
  ASSERT_EQ(run.summary.best_x.size(), 12u);
  double sum = 0.0;
  for (const std::string scenario : {"step", "climb"})
    for (std::size_t i = 0; i < 16; ++i) sum += variant_alone(scenario, i, run.summary.best_x);
  EXPECT_NEAR(run.summary.best_f, sum / 32.0, 1e-12 * run.summary.best_f);
  EXPECT_EQ(run.summary.best_f, step_climb()(run.summary.best_x));
  ASSERT_TRUE(run.extras.held_out.is_object());
  EXPECT_EQ(run.extras.held_out["flights"], 128);  // the test set never includes climb
  EXPECT_EQ(run.extras.generalisation.size(), 3u);
}

// robust:step is the one-scenario case: the record of a fixed run is the one quadtune gave before
// robust problems could fly several scenarios (`quadtune tune --optimizer random --problem
// robust:step --budget 8 --seed 3 --json` at 54f27e9).
TEST(RobustScenarios, RobustStepIsUnchanged) {
  const QuadrotorTuningProblem robust_step = make_quadrotor_problem("robust:step");
  EXPECT_EQ(robust_step.definition().scenarios, std::vector<std::string>{"step"});
  EXPECT_EQ(robust_step.flights().size(), 16u);
  const TuningRun run = run_tuning(builtin_optimizers().make("random"), "robust:step", {}, 8, 3);
  EXPECT_EQ(run.summary.best_f, 0.5992656060165812);
  EXPECT_EQ(run.extras.held_out["failures"], 23);
}

TEST(RobustScenarios, AnyScenarioListIsAProblem) {
  const QuadrotorTuningProblem p = make_quadrotor_problem("robust:climb+step");
  ASSERT_EQ(p.flights().size(), 32u);
  EXPECT_EQ(p.flight_table(0).steps(), 10000);
  const std::vector<double> x = p.paper_point();
  const std::vector<double> j = p.flight_fitness(x), k = step_climb().flight_fitness(x);
  for (std::size_t i = 0; i < 16; ++i) {
    EXPECT_EQ(j[i], k[16 + i]) << i;
    EXPECT_EQ(j[16 + i], k[i]) << i;
  }
  // A 70 s scenario: its flights take that table.
  const QuadrotorTuningProblem eight = make_quadrotor_problem("robust:figure8");
  EXPECT_EQ(eight.flight_table(3).steps(), 70000);
  EXPECT_EQ(eight.residual_count(), 16u * 4 * 70000);
}

TEST(RobustScenarios, BadNamesAreOneLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"robust:", "names no scenario"},
      {"robust:step+", "has an empty scenario"},
      {"robust:+step", "has an empty scenario"},
      {"robust:step+nosuch", "unknown scenario 'nosuch'"},
      {"robust:step+step", "lists scenario 'step' twice"},
  };
  for (const auto& [name, message] : cases) {
    try {
      make_problem(name);
      ADD_FAILURE() << name << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
    for (const std::string& args :
         {std::string("tune --optimizer random --budget 2 --problem ") + name,
          std::string("variants ") + name}) {
      const testing::CliRun r = run_quadtune_cli(args);
      EXPECT_EQ(r.status, 2) << args;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
      EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    }
  }
}

// The command line: `simulate --scenario climb`, `quadtune list`, and `variants` of a robust
// problem over several scenarios (the same 16 training variants).
TEST(RobustScenarios, TheToolKnowsClimbAndTheFamily) {
  const testing::CliRun sim = run_quadtune_cli("simulate --scenario climb --json");
  ASSERT_EQ(sim.status, 0) << sim.err;
  const nlohmann::json out = nlohmann::json::parse(sim.out);
  EXPECT_NEAR(out["J"].get<double>(), 0.2599789241,
              1e-4 * 0.2599789241);  // docs/model.md section 11
  EXPECT_EQ(out["steps"], 10000);
  const testing::CliRun list = run_quadtune_cli("list");
  ASSERT_EQ(list.status, 0);
  EXPECT_NE(list.out.find("\n  climb "), std::string::npos);
  EXPECT_NE(list.out.find("\n  robust:step+climb "), std::string::npos);
  EXPECT_NE(list.out.find("\n  robust:S1+S2+... "), std::string::npos);
  const testing::CliRun a = run_quadtune_cli("variants robust:step+climb --json");
  const testing::CliRun b = run_quadtune_cli("variants robust:step --json");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(nlohmann::json::parse(a.out)["variants"], nlohmann::json::parse(b.out)["variants"]);
  EXPECT_EQ(nlohmann::json::parse(a.out)["problem"], "robust:step+climb");
}

}  // namespace
}  // namespace quadtune
