// The bi-objective quadrotor problems mo:P (problems/multi_objective_problems.h): (J, effort)
// from the same flights in one pass, bit for bit the same on the batch and the scalar path; J the
// problem P's own J; the effort docs/model.md section 9.6's, averaged over the flights; bad names
// refused in one line; and NSGA-II beating random sampling's hypervolume on mo:step at a fixed
// budget.

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/optimizers/minimize.h"
#include "quadtune/optimizers/random.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/problems/mo_reference.h"
#include "quadtune/problems/multi_objective_problems.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/problems/robust_problem.h"
#include "tests/error_of.h"

namespace quadtune {
namespace {

using quadtune::testing::error_of;

// Points of a problem's box: the paper's, the lower corner (no feedback), the upper corner (which
// diverges on step) and a few uniform draws.
std::vector<std::vector<double>> probe_points(const QuadrotorTuningProblem& problem,
                                              std::size_t draws) {
  std::vector<std::vector<double>> points = {problem.paper_point(), problem.lower_bounds(),
                                             problem.upper_bounds()};
  Random random(7);
  for (std::size_t k = 0; k < draws; ++k) {
    std::vector<double> x;
    for (std::size_t i = 0; i < problem.dimension(); ++i)
      x.push_back(random.uniform(problem.lower_bounds()[i], problem.upper_bounds()[i]));
    points.push_back(x);
  }
  return points;
}

void expect_paths_agree(const std::string& name, std::size_t draws) {
  const MultiObjectiveProblem mo = make_multi_objective_problem(name);
  const QuadrotorTuningProblem quadrotor = make_tradeoff_quadrotor_problem(name);
  const std::vector<std::vector<double>> points = probe_points(quadrotor, draws);
  std::vector<double> flat;
  for (const auto& x : points) flat.insert(flat.end(), x.begin(), x.end());
  std::vector<double> batch(points.size() * 2);
  mo.batch_objective(PointSet{flat, mo.dimension()}, batch);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<double> scalar(2);
    mo.objective(points[i], scalar);
    EXPECT_EQ(batch[2 * i], scalar[0]) << name << " point " << i;
    EXPECT_EQ(batch[2 * i + 1], scalar[1]) << name << " point " << i;
    // J is P's J, bit for bit, though P flies its nominal flights in the idealised loop.
    EXPECT_EQ(scalar[0], quadrotor(points[i])) << name << " point " << i;
    EXPECT_GE(scalar[1], 0.0);
  }
}

TEST(MultiObjectiveProblems, BatchAndScalarPathsAgreeBitForBitOnStep) {
  expect_paths_agree("mo:step", 9);
}

TEST(MultiObjectiveProblems, BatchAndScalarPathsAgreeBitForBitOnLoopAndRobustProblems) {
  expect_paths_agree("mo:loop:attitude", 3);
  expect_paths_agree("mo:robust:step", 1);
  expect_paths_agree("mo:robust:step+climb", 0);
}

// The effort is the mean of the flights' own efforts (docs/model.md section 9.6), each flight's
// measured by the flight loop: for a robust problem, the runs of its variants.
TEST(MultiObjectiveProblems, TheEffortIsTheMeanOverTheSameFlightsAsJ) {
  const QuadrotorTuningProblem robust = make_tradeoff_quadrotor_problem("mo:robust:step");
  const std::vector<double> x = robust.paper_point();
  std::vector<double> efforts, js;
  for (std::size_t f = 0; f < robust.flights().size(); ++f) {
    const SimulationResult<double> run = robust.simulate(x, f);
    ASSERT_TRUE(run.has_flight_metrics);
    efforts.push_back(run.effort);
    js.push_back(robust.fitness_of(run));
  }
  std::vector<double> objectives(2);
  tradeoff_objectives(robust, x, objectives);
  EXPECT_NEAR(objectives[0], mean_fitness(js), 1e-12);
  EXPECT_NEAR(objectives[1], mean_fitness(efforts), 1e-12);
  EXPECT_GT(objectives[1], 0.0);
  // With no feedback the vehicle only compensates gravity: every rotor at the hover speed.
  const QuadrotorTuningProblem step = make_tradeoff_quadrotor_problem("mo:step");
  tradeoff_objectives(step, step.lower_bounds(), objectives);
  EXPECT_NEAR(objectives[1], 0.0, 1e-12);
}

TEST(MultiObjectiveProblems, BadNamesAndSettingsAreRefusedInOneLine) {
  for (const char* name : {"mo:", "mo:nope", "mo:sphere:3", "mo:mo:step", "mo:zdt1:3",
                           "mo:robust:step+nope", "zdt1:1", "zdt3:4", "pareto"}) {
    const std::string error = error_of([&] { make_multi_objective_problem(name); });
    EXPECT_FALSE(error.empty()) << name;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  ModelSettings weighted;
  weighted.effort_weight = 0.1;
  EXPECT_NE(
      error_of([&] { make_multi_objective_problem("mo:step", weighted); }).find("effort_weight"),
      std::string::npos);
}

TEST(MultiObjectiveProblems, EveryProblemHasAHypervolumeFrame) {
  for (const char* name : {"mo:step", "mo:loop:yaw", "mo:robust:step+climb"}) {
    const MultiObjectiveProblem p = make_multi_objective_problem(name);
    ASSERT_TRUE(p.reference.has_value()) << name;
    EXPECT_EQ(p.reference->validate(), "") << name;
    EXPECT_EQ(validate(p), "") << name;
    if (!MultiObjectiveReferences::builtin().find(name)) {
      // The rule: the nadir's J is that of no feedback at all.
      const QuadrotorTuningProblem q = make_tradeoff_quadrotor_problem(name);
      EXPECT_EQ(p.reference->nadir[0], q(q.lower_bounds())) << name;
      EXPECT_EQ(p.reference->nadir[1], 1.0) << name;
    }
  }
}

// The file's fronts are non-dominated and their stored hypervolumes are theirs (parse checks
// both); a malformed file is refused in one line.
TEST(MultiObjectiveProblems, TheReferenceFileIsCheckedWhenParsed) {
  for (const MultiObjectiveReferenceEntry& e : MultiObjectiveReferences::builtin().entries()) {
    std::vector<double> values;
    for (const auto& p : e.front) values.insert(values.end(), p.begin(), p.end());
    EXPECT_EQ(*e.reference.front_hypervolume, e.reference.hypervolume(values)) << e.problem;
    EXPECT_GT(*e.reference.front_hypervolume, 0.0) << e.problem;
  }
  const std::string good_entry =
      R"({"function_id": 1, "ideal": [0, 0], "nadir": [2, 1], "front": [[1, 0.5]],
          "front_hypervolume": 0.25})";
  EXPECT_NO_THROW(MultiObjectiveReferences::parse(R"({"version": 1, "problems": {"mo:step": )" +
                                                  good_entry + "}}"));
  for (const std::string& bad :
       {std::string("{"), std::string(R"({"problems": {}})"),
        std::string(R"({"version": 1, "problems": {"mo:step": {"function_id": 1, "ideal": [0, 0],
           "nadir": [0, 1], "front": [[1, 0.5]], "front_hypervolume": 0.25}}})"),
        std::string(R"({"version": 1, "problems": {"mo:step": {"function_id": 1, "ideal": [0, 0],
           "nadir": [2, 1], "front": [[1, 0.5], [1.5, 0.6]], "front_hypervolume": 0.25}}})"),
        std::string(R"({"version": 1, "problems": {"mo:step": {"function_id": 1, "ideal": [0, 0],
           "nadir": [2, 1], "front": [[1, 0.5]], "front_hypervolume": 0.3}}})")}) {
    const std::string error = error_of([&] { MultiObjectiveReferences::parse(bad); });
    EXPECT_FALSE(error.empty()) << bad;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

// At a fixed budget, with fixed seeds, NSGA-II's median hypervolume on mo:step beats random
// sampling's by a margin. Measured at 480 evaluations in the frame of configs/mo_reference.json
// version 1, seeds 1-3: nsga2 0.629, 0.555, 0.622 (median 0.622), random 0.473, 0.510, 0.523
// (0.510); seeds 4-5: nsga2 0.545, 0.566, random 0.476, 0.506.
TEST(MultiObjectiveProblems, Nsga2BeatsRandomSamplingOnStep) {
  const MultiObjectiveProblem problem = make_multi_objective_problem("mo:step");
  const OptimizerRegistry registry = builtin_optimizers();
  auto median_hypervolume = [&](const std::string& optimizer) {
    std::vector<double> volumes;
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
      volumes.push_back(*minimize(registry.make(optimizer), problem, {480, seed, {}}).hypervolume);
    std::sort(volumes.begin(), volumes.end());
    return volumes[1];
  };
  const double nsga2 = median_hypervolume("nsga2");
  const double random = median_hypervolume("random");
  EXPECT_GT(nsga2, random + 0.05) << "nsga2 " << nsga2 << ", random " << random;
}

}  // namespace
}  // namespace quadtune
