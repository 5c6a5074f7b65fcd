// The batched fitness (problems/quadrotor_batch.h): candidates side by side in SIMD lanes run
// the same closed loop, with the same arithmetic (plant/sincos.h), as the scalar path, so every
// lane's J_i and J are the scalar ones bit for bit, and a diverging lane fails at the same step,
// with the same penalty, as it does alone (tests/test_one_arithmetic.cpp covers every problem and
// every realism setting).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "quadtune/plant/batch_simulator.h"
#include "quadtune/plant/simd.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/problems/quadrotor_batch.h"
#include "quadtune/problems/quadrotor_simulation.h"

namespace quadtune {
namespace {

// Points of `problem` that diverge: a negative attitude Kp (measured, Kp = -5 fails at 0.632 s,
// -0.5 at 8.268 s) and gains so large that the first step overflows.
std::vector<std::vector<double>> diverging_points(const QuadrotorTuningProblem& problem) {
  std::vector<std::vector<double>> points;
  const std::vector<double> paper = problem.paper_point();
  if (problem.name() == "step") {
    for (double kp : {-5.0, -0.5, -50.0}) {
      std::vector<double> k = paper;
      k[6] = kp;
      points.push_back(k);
    }
    std::vector<double> k = paper;
    k[3] = 1e300;  // Kp_z: the thrust overflows at once
    points.push_back(k);
  } else {  // loop:attitude
    for (double kp : {-5.0, -0.5, -50.0, -1e300}) points.push_back({kp, paper[1], paper[2]});
  }
  return points;
}

// `count` points: every third one (from the first) diverges, the others are drawn uniformly in
// the box.
std::vector<double> test_points(const QuadrotorTuningProblem& problem, std::size_t count) {
  const std::vector<std::vector<double>> diverging = diverging_points(problem);
  std::mt19937_64 random(count);
  std::vector<double> points;
  for (std::size_t i = 0; i < count; ++i) {
    if (i % 3 == 0) {
      const std::vector<double>& k = diverging[(i / 3) % diverging.size()];
      points.insert(points.end(), k.begin(), k.end());
      continue;
    }
    for (std::size_t j = 0; j < problem.dimension(); ++j)
      points.push_back(std::uniform_real_distribution<double>(problem.lower_bounds()[j],
                                                              problem.upper_bounds()[j])(random));
  }
  return points;
}

class BatchMatchesScalar : public ::testing::TestWithParam<std::tuple<const char*, std::size_t>> {};

TEST_P(BatchMatchesScalar, EveryLaneIsTheScalarRun) {
  const auto [name, count] = GetParam();
  const QuadrotorTuningProblem problem = make_quadrotor_problem(name);
  const std::vector<double> coordinates = test_points(problem, count);
  const PointSet points{coordinates, problem.dimension()};
  ASSERT_EQ(points.size(), count);

  std::vector<double> values(count, std::numeric_limits<double>::quiet_NaN());
  evaluate_quadrotor_batch(problem, points, values);

  std::vector<LoopGains<double>> gains;
  for (std::size_t i = 0; i < count; ++i) gains.push_back(problem.loop_gains(points[i]));
  const std::vector<SimulationResult<double>> runs =
      simulate_quadrotor_batch(problem.settings(), problem.reference_table(), gains);
  ASSERT_EQ(runs.size(), count);

  std::size_t diverged = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string what = std::string(name) + " point " + std::to_string(i);
    const SimulationResult<double> scalar = problem.simulate(points[i]);
    const double j = problem(points[i]);
    ASSERT_EQ(runs[i].diverged, scalar.diverged) << what;
    EXPECT_EQ(runs[i].steps, scalar.steps) << what;
    EXPECT_EQ(runs[i].planned_steps, scalar.planned_steps) << what;
    EXPECT_EQ(runs[i].duration, scalar.duration) << what;
    ASSERT_EQ(runs[i].rmse.size(), scalar.rmse.size()) << what;
    for (std::size_t loop = 0; loop < scalar.rmse.size(); ++loop)
      EXPECT_EQ(runs[i].rmse[loop], scalar.rmse[loop]) << what << " J_" << loop_name(loop);
    if (scalar.diverged) {
      ++diverged;
      // The same failing step gives exactly the same penalty.
      EXPECT_EQ(runs[i].failure_time, scalar.failure_time) << what;
      EXPECT_EQ(values[i], j) << what;
      EXPECT_GT(values[i], 1000.0) << what;
    } else {
      EXPECT_EQ(values[i], j) << what;
      EXPECT_LT(values[i], 1000.0) << what;
    }
  }
  EXPECT_GE(diverged, (count + 2) / 3) << "every third point diverges";
}

INSTANTIATE_TEST_SUITE_P(Sizes, BatchMatchesScalar,
                         ::testing::Combine(::testing::Values("step", "loop:attitude"),
                                            ::testing::Values<std::size_t>(1, 7, 8, 9, 17)),
                         [](const auto& info) {
                           std::string name = std::get<0>(info.param);
                           for (char& c : name)
                             if (c == ':') c = '_';
                           return name + "_" + std::to_string(std::get<1>(info.param));
                         });

// The divergers fail at their own steps while a stable candidate runs on beside them.
TEST(BatchFitness, DivergersFailAtTheirOwnSteps) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  std::vector<LoopGains<double>> gains;
  for (const std::vector<double>& k : diverging_points(problem))
    gains.push_back(problem.loop_gains(k));
  gains.push_back(problem.loop_gains(problem.paper_point()));
  const auto runs = simulate_quadrotor_batch(problem.settings(), problem.reference_table(), gains);
  ASSERT_EQ(runs.size(), 5u);
  EXPECT_NEAR(runs[0].failure_time, 0.632, 0.05);  // Kp_phitheta = -5
  EXPECT_NEAR(runs[1].failure_time, 8.268, 0.5);   // -0.5
  EXPECT_LT(runs[2].failure_time, runs[0].failure_time);
  EXPECT_LE(runs[3].steps, 2);     // Kp_z = 1e300 overflows at once
  EXPECT_FALSE(runs[4].diverged);  // the paper's gains, beside them
  EXPECT_EQ(runs[4].steps, runs[4].planned_steps);
  EXPECT_NEAR(problem.fitness_of(runs[4]), 0.436295, 0.436295e-4);
}

// A candidate's J does not depend on its lane, its group or the other candidates.
TEST(BatchFitness, IndependentOfLaneAndNeighbours) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  const std::vector<double> coordinates = test_points(problem, 13);
  const PointSet points{coordinates, problem.dimension()};
  std::vector<double> together(points.size());
  evaluate_quadrotor_batch(problem, points, together);
  for (std::size_t i : {0u, 4u, 12u}) {
    double alone = 0.0;
    evaluate_quadrotor_batch(problem, PointSet{points[i], problem.dimension()},
                             std::span<double>(&alone, 1));
    EXPECT_EQ(alone, together[i]) << "point " << i;
  }
}

// A lane whose candidate diverges takes the next pending candidate at once (refill): here the
// candidates in lane 0 diverge at the first steps, so lane 0 flies candidates 0, kLanes and
// kLanes + 1 while the other lanes are still in their first flights, and each refilled candidate
// gets the J it gets alone, bit for bit, though it flies its steps beside other lanes' later ones.
TEST(BatchFitness, ARefilledLaneGivesTheCandidatesJAlone) {
  using Batch = xsimd::batch<double>;
  constexpr std::size_t kLanes = Batch::size;
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  std::vector<std::vector<double>> points;
  std::vector<double> overflowing = problem.paper_point(), tilting = problem.paper_point();
  overflowing[3] = 1e300;  // Kp_z: the thrust overflows at once
  tilting[6] = -5.0;       // a negative attitude Kp fails at 0.632 s
  points.push_back(overflowing);
  std::mt19937_64 random(5);
  for (std::size_t i = 1; i < kLanes; ++i) {
    std::vector<double> k = problem.paper_point();
    for (double& g : k) g *= std::uniform_real_distribution<double>(0.7, 1.3)(random);
    points.push_back(k);
  }
  points.push_back(overflowing);  // candidate kLanes, into lane 0, diverges at once too
  points.push_back(tilting);      // candidate kLanes + 1, into lane 0 again
  points.push_back(problem.paper_point());

  std::vector<LoopGains<double>> gains;
  for (const std::vector<double>& k : points) gains.push_back(problem.loop_gains(k));
  std::array<LoopGains<double>, kLanes> in_lane;
  in_lane.fill(gains[0]);
  auto lane_batches = [&] {
    LoopGains<Batch> out;
    for (int loop = 0; loop < kLoopCount; ++loop) {
      std::array<double, kLanes> kp, ki, kd;
      for (std::size_t lane = 0; lane < kLanes; ++lane) {
        kp[lane] = in_lane[lane][loop].kp;
        ki[lane] = in_lane[lane][loop].ki;
        kd[lane] = in_lane[lane][loop].kd;
      }
      out[loop] = {Batch::load_unaligned(kp.data()), Batch::load_unaligned(ki.data()),
                   Batch::load_unaligned(kd.data())};
    }
    return out;
  };
  const ModelSettings& s = problem.settings();
  const QuadrotorParameters& p = s.plant.parameters;
  DecentralizedPid<Batch> pid(lane_batches(), s.pid, p.mass, p.gravity);
  const QuadrotorLoop<Batch> loop(s.plant, pid);
  std::vector<std::size_t> lane_of(points.size(), kLanes);
  const std::vector<SimulationResult<double>> runs =
      run_refilling_batch(loop, problem.reference_table(), s.plant.divergence_angle, points.size(),
                          [&](std::size_t lane, std::size_t candidate) {
                            lane_of[candidate] = lane;
                            in_lane[lane] = gains[candidate];
                            pid.set_gains(lane_batches());
                          });
  ASSERT_EQ(runs.size(), points.size());
  EXPECT_EQ(lane_of[kLanes], 0u);
  EXPECT_EQ(lane_of[kLanes + 1], 0u) << "lane 0 is refilled twice before any other lane is free";
  EXPECT_TRUE(runs[kLanes].diverged);
  EXPECT_TRUE(runs[kLanes + 1].diverged);
  EXPECT_NEAR(runs[kLanes + 1].failure_time, 0.632, 0.05);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const SimulationResult<double> alone = problem.simulate(points[i]);
    EXPECT_EQ(runs[i].steps, alone.steps) << i;
    EXPECT_EQ(runs[i].rmse, alone.rmse) << i;
    EXPECT_EQ(problem.fitness_of(runs[i]), problem(points[i])) << i;
  }
}

TEST(BatchFitness, EmptyBatch) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("loop:yaw");
  evaluate_quadrotor_batch(problem, PointSet{{}, problem.dimension()}, {});
  EXPECT_TRUE(simulate_quadrotor_batch(problem.settings(), problem.reference_table(), {}).empty());
}

// Bad points are refused as the scalar objective refuses them, before anything runs.
TEST(BatchFitness, RefusesWhatTheScalarPathRefuses) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("loop:position");
  std::vector<double> values(2);
  std::vector<double> wrong_size(5, 1.0);
  EXPECT_THROW(evaluate_quadrotor_batch(problem, PointSet{wrong_size, 5}, values),
               std::invalid_argument);
  std::vector<double> not_finite = {1.0, 1.0, 1.0, 1.0, std::nan(""), 1.0};
  EXPECT_THROW(evaluate_quadrotor_batch(problem, PointSet{not_finite, 3}, values),
               std::invalid_argument);
}

// The problems' generic form evaluates batches through the lanes.
TEST(BatchFitness, GenericProblemUsesTheBatchPath) {
  auto quadrotor = std::make_shared<const QuadrotorTuningProblem>(make_quadrotor_problem("step"));
  const Problem p = as_generic_problem(quadrotor);
  ASSERT_TRUE(static_cast<bool>(p.batch_objective));
  const std::vector<double> coordinates = test_points(*quadrotor, 9);
  const PointSet points{coordinates, p.dimension()};
  std::vector<double> from_generic(9), direct(9);
  p.batch_objective(points, from_generic);
  evaluate_quadrotor_batch(*quadrotor, points, direct);
  EXPECT_EQ(from_generic, direct);
  std::vector<double> through_helper(9);
  evaluate_batch(p, points, through_helper);
  EXPECT_EQ(through_helper, direct);
}

// The one sin and cos of every path (plant/sincos.h, on the lanes here) is within an ulp of the C
// library's within pi/4 (the fdlibm polynomials), and within two after the reduction by pi/2 up to
// sincos_library_beyond, where the C library's own takes over.
TEST(BatchTrig, WithinAnUlpOrTwoOfTheCLibrary) {
  using Batch = xsimd::batch<double>;
  constexpr std::size_t kLanes = Batch::size;
  auto ulps = [](double a, double b) {
    const double ulp =
        std::nextafter(std::abs(b), std::numeric_limits<double>::infinity()) - std::abs(b);
    return std::abs(a - b) / ulp;
  };
  std::mt19937_64 random(7);
  for (double range :
       {std::numbers::pi / 4, 0.75 * std::numbers::pi, 3.0, 100.0, 2.0 * sincos_library_beyond}) {
    const double allowed = range <= std::numbers::pi / 4 ? 1.0 : 2.0;
    std::uniform_real_distribution<double> angle(-range, range);
    double worst = 0.0;
    for (int trial = 0; trial < 20000; ++trial) {
      std::array<double, kLanes> x, s, c;
      for (double& v : x) v = angle(random);
      if (trial == 0) x[0] = 0.0, x[1] = -0.0, x[2] = 1e-300, x[3] = std::numbers::pi / 4;
      Batch sin_x, cos_x;
      SinCos<Batch>::of(Batch::load_unaligned(x.data()), sin_x, cos_x);
      sin_x.store_unaligned(s.data());
      cos_x.store_unaligned(c.data());
      for (std::size_t lane = 0; lane < kLanes; ++lane) {
        worst =
            std::max({worst, ulps(s[lane], std::sin(x[lane])), ulps(c[lane], std::cos(x[lane]))});
        ASSERT_LE(ulps(s[lane], std::sin(x[lane])), allowed) << "sin " << x[lane];
        ASSERT_LE(ulps(c[lane], std::cos(x[lane])), allowed) << "cos " << x[lane];
      }
    }
    RecordProperty("worst_ulps_within_" + std::to_string(range), std::to_string(worst));
  }
}

}  // namespace
}  // namespace quadtune
