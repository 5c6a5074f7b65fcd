// Data profiles (Moré & Wild 2009, eq. 2.2-2.3) and performance profiles (Dolan & Moré 2002) on
// hand-made histories, every expected value worked out by hand from the formulas; and the
// report's profile sets pair runs by (problem, repetition).

#include <gtest/gtest.h>

#include <limits>
#include <optional>
#include <vector>

#include "quadtune/reports/dfo_profiles.h"
#include "quadtune/reports/profile_sets.h"

namespace {

using namespace quadtune::reports;

RunHistory run(std::vector<std::pair<double, double>> improvements, double evaluations) {
  RunHistory r;
  r.improvements = std::move(improvements);
  r.evaluations = evaluations;
  r.seconds = evaluations * 1e-3;
  return r;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// Three problems, two solvers A and B (all values chosen away from the tests' edges):
//   p1, n = 3: A 10 -> 4 (at 5) -> 0.5 (at 20);   B 8 -> 0 (at 10).            f_L = 0
//   p2, n = 1: A 6 -> 2 (at 4);                    B 6 -> 3 (at 2) -> 2.5 (at 9). f_L = 2
//   p3, n = 4: A 1 -> 0.9 (at 3);                  B has no run.                  f_L = 0.9
std::vector<ProfileProblem> problems() {
  return {
      {"p1", 3, {run({{1, 10}, {5, 4}, {20, 0.5}}, 30), run({{1, 8}, {10, 0}}, 30)}},
      {"p2", 1, {run({{1, 6}, {4, 2}}, 10), run({{1, 6}, {2, 3}, {9, 2.5}}, 10)}},
      {"p3", 4, {run({{1, 1}, {3, 0.9}}, 5), std::nullopt}},
  };
}

TEST(DfoProfiles, TheConvergenceTestUsesTheRunsOwnFirstPoint) {
  // f(x0) - f(x) >= (1 - tau)(f(x0) - f_L) with f(x0) = 10, f_L = 0: f <= 1 at tau = 0.1.
  const RunHistory a = run({{1, 10}, {5, 4}, {20, 0.5}}, 30);
  EXPECT_EQ(first_value(a), 10.0);
  EXPECT_EQ(evaluations_to_converge(a, 0.0, 1e-1), 20.0);
  EXPECT_EQ(evaluations_to_converge(a, 0.0, 0.7), 5.0);            // f <= 7
  EXPECT_EQ(evaluations_to_converge(a, 0.0, 1e-3), std::nullopt);  // f <= 0.01 never
  // A run that starts at f_L passes at its first evaluation.
  EXPECT_EQ(evaluations_to_converge(run({{1, 2}}, 5), 2.0, 1e-5), 1.0);
  EXPECT_EQ(evaluations_to_converge(run({}, 5), 0.0, 0.1), std::nullopt);
}

TEST(DfoProfiles, ConvergenceTimesOnHandMadeHistories) {
  const ConvergenceTimes t = convergence_times(problems(), 1e-1);
  ASSERT_EQ(t.times.size(), 3u);
  EXPECT_EQ(t.dimensions, (std::vector<std::size_t>{3, 1, 4}));
  // p1: A needs f <= 1 (f0 10): 20; B needs f <= 0.8 (f0 8): 10.
  EXPECT_EQ(t.times[0][0], 20.0);
  EXPECT_EQ(t.times[0][1], 10.0);
  // p2, f_L = 2: A needs f <= 2.4 (f0 6): 4; B needs f <= 2.4: never (2.5 at best).
  EXPECT_EQ(t.times[1][0], 4.0);
  EXPECT_EQ(t.times[1][1], std::nullopt);
  // p3: A reaches f_L itself at 3; B has no run, a failure.
  EXPECT_EQ(t.times[2][0], 3.0);
  EXPECT_EQ(t.times[2][1], std::nullopt);
}

TEST(DfoProfiles, DataProfileCountsSimplexGradients) {
  const ConvergenceTimes t = convergence_times(problems(), 1e-1);
  // A: t/(n+1) = 20/4 = 5, 4/2 = 2, 3/5 = 0.6;  B: 10/4 = 2.5.
  const std::vector<EcdfPoint> a = data_profile(t, 0);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].x, 0.6);
  EXPECT_EQ(a[0].fraction, 1.0 / 3.0);
  EXPECT_EQ(a[1].x, 2.0);
  EXPECT_EQ(a[1].fraction, 2.0 / 3.0);
  EXPECT_EQ(a[2].x, 5.0);
  EXPECT_EQ(a[2].fraction, 1.0);
  const std::vector<EcdfPoint> b = data_profile(t, 1);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].x, 2.5);
  EXPECT_EQ(b[0].fraction, 1.0 / 3.0);
  // d_s(alpha) = |{p : t_ps/(n_p+1) <= alpha}| / |P|.
  EXPECT_EQ(data_profile_at(t, 0, 0.5), 0.0);
  EXPECT_EQ(data_profile_at(t, 0, 2.0), 2.0 / 3.0);
  EXPECT_EQ(data_profile_at(t, 0, 4.99), 2.0 / 3.0);
  EXPECT_EQ(data_profile_at(t, 1, 2.4), 0.0);
  EXPECT_EQ(data_profile_at(t, 1, 100.0), 1.0 / 3.0);
}

TEST(DfoProfiles, PerformanceProfileRatiosAndFailuresAtInfinity) {
  const ConvergenceTimes t = convergence_times(problems(), 1e-1);
  // r_{p,s} = t_ps / min_s t_ps: A 20/10 = 2, 4/4 = 1, 3/3 = 1; B 10/10 = 1, fails p2 and p3.
  const std::vector<EcdfPoint> a = performance_profile(t, 0);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].x, 1.0);
  EXPECT_EQ(a[0].fraction, 2.0 / 3.0);
  EXPECT_EQ(a[1].x, 2.0);
  EXPECT_EQ(a[1].fraction, 1.0);
  const std::vector<EcdfPoint> b = performance_profile(t, 1);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].x, 1.0);
  EXPECT_EQ(b[0].fraction, 1.0 / 3.0);
  // rho_s(1) is the share of problems on which s is (jointly) fastest; a failure never counts.
  EXPECT_EQ(performance_profile_at(t, 0, 1.0), 2.0 / 3.0);
  EXPECT_EQ(performance_profile_at(t, 1, 1.0), 1.0 / 3.0);
  EXPECT_EQ(performance_profile_at(t, 1, kInf), 1.0 / 3.0);
  EXPECT_EQ(performance_profile_at(t, 0, 1.99), 2.0 / 3.0);
}

TEST(DfoProfiles, TighterToleranceFailsMore) {
  // tau = 1e-3: p1 A needs f <= 0.01 (never), B f <= 0.008 (10); p2 A 4 (f_L itself), B never;
  // p3 A 3.
  const ConvergenceTimes t = convergence_times(problems(), 1e-3);
  EXPECT_EQ(t.times[0][0], std::nullopt);
  EXPECT_EQ(t.times[0][1], 10.0);
  EXPECT_EQ(t.times[1][0], 4.0);
  EXPECT_EQ(data_profile_at(t, 0, kInf), 2.0 / 3.0);
  EXPECT_EQ(performance_profile_at(t, 1, 1.0), 1.0 / 3.0);
}

TEST(DfoProfiles, TheReportPairsRunsByProblemAndRepetition) {
  CampaignData data;
  data.optimizers = {"a", "b"};
  data.problems = {"q"};
  // Seeds differ per optimizer (derived from the cell); repetitions pair them.
  const auto record = [](const std::string& optimizer, unsigned long long seed,
                         unsigned long long repetition,
                         std::vector<std::pair<double, double>> history) {
    RunRecord r;
    r.optimizer = optimizer;
    r.problem = "q";
    r.seed = seed;
    r.repetition = repetition;
    r.evaluations = 10;
    r.best_f = history.back().second;
    r.best_x = {0.0, 0.0};
    r.history = std::move(history);
    return r;
  };
  data.records = {record("a", 11, 0, {{1, 4}, {6, 1}}), record("b", 21, 0, {{1, 4}, {3, 2}}),
                  record("a", 12, 1, {{1, 5}, {2, 3}}), record("b", 22, 1, {{1, 5}, {8, 0}})};
  const ProfileSet set = profile_set(data, {"q"}, "q");
  ASSERT_EQ(set.pairs.size(), 2u);
  ASSERT_EQ(set.by_tolerance.size(), 3u);
  EXPECT_EQ(set.pairs[0].dimension, 2u);
  const ConvergenceTimes& t = set.by_tolerance[0];  // tau = 0.1
  // Repetition 0, f_L = 1: a at 6, b never (2 > 1.3). Repetition 1, f_L = 0: a never, b at 8.
  EXPECT_EQ(t.times[0][0], 6.0);
  EXPECT_EQ(t.times[0][1], std::nullopt);
  EXPECT_EQ(t.times[1][0], std::nullopt);
  EXPECT_EQ(t.times[1][1], 8.0);
  EXPECT_EQ(data_profile_at(t, 0, 2.0), 0.5);  // 6 / 3 = 2 simplex gradients
  EXPECT_EQ(data_profile_at(t, 1, 2.0), 0.0);  // 8 / 3 > 2
}

}  // namespace
