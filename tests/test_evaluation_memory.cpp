// A run's memory of its points (optimizers/evaluation_memory.h) and the process's memory of its
// held-out tests (problems/held_out.h): a repeat is answered with the value the first evaluation
// gave, without evaluating again, and a run with the memory is the run without it.

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <vector>

#include "quadtune/campaign/tuning_run.h"
#include "quadtune/optimizers/evaluation_memory.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/problems/held_out.h"
#include "quadtune/problems/problem_registry.h"

namespace quadtune {
namespace {

// A 2-D problem whose objective and batch objective count what they evaluate: each call's
// points, in order.
struct CountingProblem {
  std::shared_ptr<std::vector<std::vector<double>>> evaluated =
      std::make_shared<std::vector<std::vector<double>>>();
  std::shared_ptr<std::size_t> batch_calls = std::make_shared<std::size_t>(0);
  Problem problem;

  CountingProblem() {
    problem.name = "counting";
    problem.lower = {-1.0, -1.0};
    problem.upper = {1.0, 1.0};
    auto log = evaluated;
    auto f = [](std::span<const double> x) { return 3.0 * x[0] + x[1] * x[1]; };
    problem.objective = [log, f](std::span<const double> x) {
      log->emplace_back(x.begin(), x.end());
      return f(x);
    };
    auto calls = batch_calls;
    problem.batch_objective = [log, calls, f](const PointSet& points, std::span<double> values) {
      ++*calls;
      for (std::size_t i = 0; i < points.size(); ++i) {
        log->emplace_back(points[i].begin(), points[i].end());
        values[i] = f(points[i]);
      }
    };
  }
};

TEST(EvaluationMemory, AnswersARepeatedPointWithoutEvaluatingIt) {
  CountingProblem counting;
  EvaluationMemory memory;
  const Problem p = memory.remembering(counting.problem);
  const std::vector<double> a = {0.5, -0.25}, b = {0.5, 0.25};
  EXPECT_EQ(p.objective(a), 1.5625);
  EXPECT_EQ(p.objective(b), 1.5625);
  EXPECT_EQ(p.objective(a), 1.5625);
  EXPECT_EQ(counting.evaluated->size(), 2u);  // a and b, once each
  EXPECT_EQ(memory.repeats().objective, 1u);
  // -0.0 is another point's bits: evaluated, never mistaken for 0.0.
  EXPECT_EQ(p.objective(std::vector<double>{0.0, 0.0}), 0.0);
  EXPECT_EQ(p.objective(std::vector<double>{-0.0, 0.0}), 0.0);
  EXPECT_EQ(counting.evaluated->size(), 4u);
}

TEST(EvaluationMemory, ABatchEvaluatesOnlyItsNewPointsOnceEach) {
  CountingProblem counting;
  EvaluationMemory memory;
  const Problem p = memory.remembering(counting.problem);
  EXPECT_EQ(p.objective(std::vector<double>{1.0, 1.0}), 4.0);
  // a, b, a again, the point already evaluated, and b again.
  const std::vector<double> coordinates = {0.5, 0.0, -0.5, 1.0, 0.5, 0.0, 1.0, 1.0, -0.5, 1.0};
  std::vector<double> values(5, -1.0);
  p.batch_objective(PointSet{coordinates, 2}, values);
  EXPECT_EQ(values, (std::vector<double>{1.5, -0.5, 1.5, 4.0, -0.5}));
  ASSERT_EQ(*counting.batch_calls, 1u);
  ASSERT_EQ(counting.evaluated->size(), 3u);  // {1, 1}, then a and b in one batch
  EXPECT_EQ((*counting.evaluated)[1], (std::vector<double>{0.5, 0.0}));
  EXPECT_EQ((*counting.evaluated)[2], (std::vector<double>{-0.5, 1.0}));
  EXPECT_EQ(memory.repeats().batch_points, 3u);
  // A batch of known points evaluates nothing; the scalar path knows the batch's points too.
  std::vector<double> again(5, -1.0);
  p.batch_objective(PointSet{coordinates, 2}, again);
  EXPECT_EQ(again, values);
  EXPECT_EQ(*counting.batch_calls, 1u);
  EXPECT_EQ(p.objective(std::vector<double>{-0.5, 1.0}), -0.5);
  EXPECT_EQ(counting.evaluated->size(), 3u);
  EXPECT_EQ(memory.repeats().batch_points, 8u);
  EXPECT_EQ(memory.repeats().objective, 1u);
}

TEST(EvaluationMemory, KeepsNothingFromAFailedEvaluation) {
  auto calls = std::make_shared<int>(0);
  Problem failing;
  failing.lower = {0.0};
  failing.upper = {1.0};
  failing.objective = [calls](std::span<const double> x) {
    if (++*calls == 1) throw std::runtime_error("first call fails");
    return x[0];
  };
  failing.batch_objective = [calls](const PointSet& points, std::span<double> values) {
    if (++*calls == 3) throw std::runtime_error("third call fails");
    for (std::size_t i = 0; i < points.size(); ++i) values[i] = points[i][0];
  };
  EvaluationMemory memory;
  const Problem p = memory.remembering(failing);
  const std::vector<double> x = {0.25};
  EXPECT_THROW(p.objective(x), std::runtime_error);
  EXPECT_EQ(p.objective(x), 0.25);  // evaluated again, since the first gave nothing
  std::vector<double> values(2);
  const std::vector<double> two = {0.5, 0.5};
  EXPECT_THROW(p.batch_objective(PointSet{two, 1}, values), std::runtime_error);
  EXPECT_EQ(memory.repeats().batch_points, 0u);  // the failed batch's own repeat is not counted
  p.batch_objective(PointSet{two, 1}, values);
  EXPECT_EQ(*calls, 4);
  EXPECT_EQ(values, (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(memory.repeats().batch_points, 1u);
}

TEST(EvaluationMemory, KeepsAtMostItsCapacity) {
  CountingProblem counting;
  EvaluationMemory memory(1);
  const Problem p = memory.remembering(counting.problem);
  const std::vector<double> a = {0.5, 0.0}, b = {0.25, 0.0};
  p.objective(a);
  p.objective(b);  // not kept: the memory is full
  p.objective(b);
  p.objective(a);
  EXPECT_EQ(counting.evaluated->size(), 3u);
  EXPECT_EQ(memory.repeats().objective, 1u);
}

// pso's swarm collapses onto loop:altitude's corner [40, 0, 20], where the box clamps it: many
// points repeat. The run through run_tuning (with the memory) is the run without it, bit for bit.
TEST(EvaluationMemory, AQuadrotorRunIsTheRunWithoutIt) {
  const OptimizerRegistry& registry = builtin_optimizers();
  const auto optimizer = registry.make("pso");
  const TuningRun remembered = run_tuning(optimizer, "loop:altitude", {}, 600, 4);
  const Summary plain = minimize(optimizer, make_problem("loop:altitude"), {600, 4, {}});
  EXPECT_EQ(remembered.summary.evaluations, plain.evaluations);
  EXPECT_EQ(remembered.summary.best_f, plain.best_f);
  EXPECT_EQ(remembered.summary.best_x, plain.best_x);
  EXPECT_EQ(remembered.summary.history, plain.history);
  ASSERT_TRUE(remembered.extras.cost);
  EXPECT_EQ(remembered.extras.cost->batch_points, 600u);
  EXPECT_GT(remembered.extras.cost->repeated_batch_points, 0u);
  EXPECT_LT(remembered.extras.cost->repeated_batch_points, 600u);
}

// A held-out test asked for again, with the same settings and gains, is the first one's result;
// other settings or gains are tested anew.
TEST(EvaluationMemory, AHeldOutTestIsRememberedByItsSettingsAndGains) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("loop:yaw");
  const std::vector<double> x = {40.0, 0.0, 20.0};
  const HeldOut first = remembered_held_out_test(problem.settings(), problem.loop_gains(x));
  const HeldOut again = remembered_held_out_test(problem.settings(), problem.loop_gains(x));
  auto without_seconds = [](const HeldOut& h) {
    nlohmann::ordered_json j = to_json(h);
    j.erase("seconds");
    return j;
  };
  EXPECT_EQ(without_seconds(again), without_seconds(first));
  EXPECT_EQ(without_seconds(first),
            without_seconds(held_out_test(problem.settings(), test_set(), problem.loop_gains(x))));
  EXPECT_LT(again.seconds, first.seconds);  // a lookup against 128 flights
  ModelSettings other = problem.settings();
  other.plant.prefilter.pole = 8.0;
  EXPECT_NE(without_seconds(remembered_held_out_test(other, problem.loop_gains(x))),
            without_seconds(first));
  const std::vector<double> y = {40.0, 0.0, 19.0};
  EXPECT_NE(without_seconds(remembered_held_out_test(problem.settings(), problem.loop_gains(y))),
            without_seconds(first));
}

}  // namespace
}  // namespace quadtune
