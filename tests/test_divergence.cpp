// Divergence (docs/model.md section 5) and its fitness penalty (section 7): a diverged run stops at
// the failing step and scores 1e3 + (T - t_f) / T, finite, and better the longer it survived.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "quadtune/plant/batch_simulator.h"
#include "quadtune/problems/fitness.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/problems/quadrotor_simulation.h"

namespace quadtune {
namespace {

// The paper's gains with a different attitude Kp. A negative Kp_phitheta makes the attitude loop
// unstable: measured, Kp = -5 fails at t = 0.632 s, Kp = -0.5 only at t = 8.268 s.
std::vector<double> with_attitude_kp(double kp) {
  std::vector<double> k(kPaperGains.begin(), kPaperGains.end());
  k[6] = kp;
  return k;
}

SimulationResult<double> run_step(const std::vector<double>& k) {
  static const ModelSettings settings;
  static const ReferenceTable table(make_scenario("step"), settings.plant.prefilter,
                                    settings.plant.dt);
  return simulate_quadrotor(settings, table,
                            expand_gains(GainLayout::kShared12, std::span<const double>(k)));
}

class DivergingGains : public ::testing::TestWithParam<double> {};

TEST_P(DivergingGains, StopsAndScoresThePenalty) {
  const ModelSettings settings;
  const auto run = run_step(with_attitude_kp(GetParam()));
  ASSERT_TRUE(run.diverged);
  EXPECT_EQ(run.duration, 10.0);
  EXPECT_EQ(run.planned_steps, 10000);
  EXPECT_GT(run.failure_time, 0.0);
  EXPECT_LE(run.failure_time, run.duration);
  EXPECT_LT(run.steps, run.planned_steps);
  // t_f is the time of the failing step, which is counted.
  EXPECT_EQ(static_cast<double>(run.steps) * settings.plant.dt, run.failure_time);
  // The RMSEs cover the samples before the failing step; they are finite.
  ASSERT_EQ(run.rmse.size(), static_cast<std::size_t>(kLoopCount));
  for (double j : run.rmse) EXPECT_TRUE(std::isfinite(j));

  const double j = fitness(run, kJointFitnessLoops, settings.divergence_penalty);
  EXPECT_EQ(j, settings.divergence_penalty + (run.duration - run.failure_time) / run.duration);
  EXPECT_TRUE(std::isfinite(j));
  EXPECT_GT(j, 1000.0);
  EXPECT_LT(j, 1001.0);

  // The problem's objective is the same number.
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  const double from_problem = problem(with_attitude_kp(GetParam()));
  EXPECT_EQ(from_problem, j);
}

INSTANTIATE_TEST_SUITE_P(AttitudeKp, DivergingGains, ::testing::Values(-5.0, -0.5, -50.0));

// A later failure is better: 1e3 + (T - t_f) / T falls as t_f grows.
TEST(Divergence, LaterFailureScoresBetter) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  const auto early = problem.simulate(with_attitude_kp(-5.0));
  const auto late = problem.simulate(with_attitude_kp(-0.5));
  ASSERT_TRUE(early.diverged);
  ASSERT_TRUE(late.diverged);
  ASSERT_LT(early.failure_time, late.failure_time);
  EXPECT_NEAR(early.failure_time, 0.632, 0.05);
  EXPECT_NEAR(late.failure_time, 8.268, 0.5);
  const double j_early = problem(with_attitude_kp(-5.0));
  const double j_late = problem(with_attitude_kp(-0.5));
  EXPECT_LT(j_late, j_early);
  // And any survivor, even a poor one, beats both.
  const double j_poor = problem(std::vector<double>(12, 0.0));
  EXPECT_LT(j_poor, j_late);
  EXPECT_LT(j_poor, 1000.0);
}

// The penalty formula itself, at the ends of its range.
TEST(Divergence, PenaltyFormula) {
  SimulationResult<double> r;
  r.diverged = true;
  r.duration = 10.0;
  r.failure_time = 10.0;  // failed at the very last step
  EXPECT_EQ(fitness(r, kJointFitnessLoops, 1e3), 1e3);
  r.failure_time = 1e-3;  // failed at the first step: no samples, no RMSE
  EXPECT_EQ(fitness(r, kJointFitnessLoops, 1e3), 1e3 + (10.0 - 1e-3) / 10.0);
  EXPECT_EQ(fitness(r, kJointFitnessLoops, 50.0), 50.0 + (10.0 - 1e-3) / 10.0);
}

// Gains so large that the states overflow (altitude, attitude, yaw): the run stops with a finite
// penalty, never NaN. A huge position gain cannot do that: the tilt limit bounds the attitude
// command whatever the position loop asks, so the run stays finite and merely tracks badly.
TEST(Divergence, OverflowingGainsNeverGiveNaN) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  for (double huge : {1e300, -1e300, 1e150}) {
    for (int index : {3, 6, 9}) {
      std::vector<double> k(kPaperGains.begin(), kPaperGains.end());
      k[static_cast<std::size_t>(index)] = huge;
      const auto run = problem.simulate(k);
      const double j = problem(k);
      EXPECT_TRUE(run.diverged) << "k[" << index << "] = " << huge;
      EXPECT_TRUE(std::isfinite(j)) << "k[" << index << "] = " << huge;
      EXPECT_GT(j, 1000.0) << "k[" << index << "] = " << huge;
    }
    std::vector<double> k(kPaperGains.begin(), kPaperGains.end());
    k[0] = huge;
    const auto run = problem.simulate(k);
    const double j = problem(k);
    EXPECT_TRUE(std::isfinite(j)) << "Kp_xy = " << huge;
    if (!run.diverged) {
      EXPECT_GT(j, 1.0) << "Kp_xy = " << huge;
      EXPECT_LT(j, 1000.0) << "Kp_xy = " << huge;
    }
  }
}

// A non-finite gain is refused: 0 * inf would make a NaN command that the tilt limit hides.
TEST(Divergence, NonFiniteGainsAreRefused) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  for (double bad :
       {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    for (int index : {0, 3, 6, 9}) {
      std::vector<double> k(kPaperGains.begin(), kPaperGains.end());
      k[static_cast<std::size_t>(index)] = bad;
      EXPECT_THROW(problem(k), std::invalid_argument) << "k[" << index << "] = " << bad;
    }
  }
}

// The per-loop problems share the penalty.
TEST(Divergence, PerLoopProblemPenalised) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("loop:attitude");
  const double j = problem(std::vector<double>{-5.0, 0.2, 2.16});
  const auto run = run_step(with_attitude_kp(-5.0));
  EXPECT_EQ(j, 1e3 + (run.duration - run.failure_time) / run.duration);
}

using LoopState = std::array<double, QuadrotorLoop<double>::kStateSize>;  // 12 + 6

// Section 5: a state that is not finite, or |phi| or |theta| beyond 1.5 rad.
TEST(Divergence, HasDivergedFlags) {
  const double angle = PlantSettings{}.divergence_angle;
  ASSERT_EQ(angle, 1.5);
  LoopState y{};
  EXPECT_FALSE(has_diverged(y, angle));
  for (std::size_t i = 0; i < y.size(); ++i) {
    for (double bad :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()}) {
      LoopState z{};
      z[i] = bad;
      EXPECT_TRUE(has_diverged(z, angle)) << "state " << i << " = " << bad;
    }
  }
  for (int index : {kPhi, kTheta}) {
    for (double value : {1.5000001, -1.5000001, 3.0}) {
      LoopState z{};
      z[static_cast<std::size_t>(index)] = value;
      EXPECT_TRUE(has_diverged(z, angle)) << "angle " << index << " = " << value;
    }
    for (double value : {1.5, -1.5, 1.0}) {  // at the limit is not beyond it
      LoopState z{};
      z[static_cast<std::size_t>(index)] = value;
      EXPECT_FALSE(has_diverged(z, angle)) << "angle " << index << " = " << value;
    }
  }
  // Large but finite positions, velocities, yaw and rates are not divergence.
  LoopState far{};
  for (int i : {kX, kY, kZ, kVx, kVy, kVz, kPsi, kPhiRate, kThetaRate, kPsiRate})
    far[static_cast<std::size_t>(i)] = 1e12;
  EXPECT_FALSE(has_diverged(far, angle));
  far[kPhi] = 0.5;
  EXPECT_TRUE(has_diverged(far, 0.4));  // the angle is a setting
}

// The batched drivers' test (diverged_lanes) flags exactly the lanes whose own state has_diverged
// flags: each lane holds one state of a mixed set, NaN, infinities, the largest doubles and angles
// at and beyond the limit among them, for the loop's 18 states and an odd count (its last value
// summed alone).
template <std::size_t N>
void expect_lanes_match(double angle) {
  using Batch = xsimd::batch<double>;
  constexpr double inf = std::numeric_limits<double>::infinity();
  constexpr double big = std::numeric_limits<double>::max();
  const double values[] = {0.0,    std::numeric_limits<double>::quiet_NaN(),
                           inf,    -inf,
                           big,    -big,
                           1e300,  angle,
                           -angle, std::nextafter(angle, 2.0),
                           3.0};
  std::vector<std::array<double, N>> states;
  for (std::size_t i = 0; i < N; ++i)
    for (double v : values) {
      std::array<double, N> y{};
      y[i] = v;
      states.push_back(y);
    }
  std::array<double, N> every_big;
  every_big.fill(big);
  every_big[kPhi] = every_big[kTheta] = 0.0;
  states.push_back(every_big);  // the sum of v - v cannot overflow
  for (std::size_t first = 0; first < states.size(); first += Batch::size) {
    std::array<Batch, N> y;
    for (std::size_t i = 0; i < N; ++i) {
      alignas(64) std::array<double, Batch::size> lanes{};
      for (std::size_t lane = 0; lane < Batch::size; ++lane)
        lanes[lane] = states[std::min(first + lane, states.size() - 1)][i];
      y[i] = Batch::load_aligned(lanes.data());
    }
    const auto flagged = diverged_lanes(y, angle);
    for (std::size_t lane = 0; lane < Batch::size; ++lane) {
      const auto& state = states[std::min(first + lane, states.size() - 1)];
      EXPECT_EQ(flagged.get(lane), has_diverged(state, angle)) << "state " << first + lane;
    }
  }
}

TEST(Divergence, LanesFlaggedAsEachLaneAlone) {
  expect_lanes_match<QuadrotorLoop<double>::kStateSize>(1.5);
  expect_lanes_match<kPlantStateSize + 5>(0.4);
}

// The divergence angle is the setting `divergence_angle`: with paper gains on `step`, the peak
// commanded tilt reaches the pi/4 limit, so a limit of 0.3 rad stops the run.
TEST(Divergence, DivergenceAngleSetting) {
  ModelSettings settings;
  set_setting(settings, "divergence_angle", "0.3");
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step", settings);
  const auto run = problem.simulate(problem.paper_point());
  ASSERT_TRUE(run.diverged);
  EXPECT_GT(problem(problem.paper_point()), 1000.0);
  const QuadrotorTuningProblem lenient = make_quadrotor_problem("step");
  EXPECT_LT(lenient(lenient.paper_point()), 1.0);
}

}  // namespace
}  // namespace quadtune
