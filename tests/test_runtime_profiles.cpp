#include "quadtune/reports/runtime_profiles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace quadtune::reports {
namespace {

// Three hand-made runs of 100 evaluations. Seconds per evaluation are powers of two (0.25,
// 0.125, 0.125), so the hitting times in seconds below are exact.
std::vector<RunHistory> three_runs() {
  return {
      {{{1.0, 50.0}, {5.0, 20.0}, {10.0, 4.0}, {40.0, 1.0}}, 100.0, 25.0},
      {{{1.0, 30.0}, {30.0, 5.0}, {60.0, 3.0}}, 100.0, 12.5},
      {{{1.0, 40.0}, {20.0, 12.0}}, 100.0, 12.5},
  };
}

// Each step's x exactly, its fraction to rounding.
void expect_steps(const std::vector<EcdfPoint>& ecdf,
                  const std::vector<std::pair<double, double>>& expected) {
  ASSERT_EQ(ecdf.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(ecdf[i].x, expected[i].first);
    EXPECT_DOUBLE_EQ(ecdf[i].fraction, expected[i].second);
  }
}

TEST(RuntimeProfileHitting, FirstImprovementAtOrBelowTheTarget) {
  const std::vector<RunHistory> runs = three_runs();
  EXPECT_EQ(hitting_evaluations(runs[0], 5.0), 10.0);
  EXPECT_EQ(hitting_evaluations(runs[0], 4.0), 10.0);  // reaching the target counts
  EXPECT_EQ(hitting_evaluations(runs[0], 3.999), 40.0);
  EXPECT_EQ(hitting_evaluations(runs[0], 1000.0), 1.0);
  EXPECT_EQ(hitting_evaluations(runs[1], 5.0), 30.0);
  EXPECT_EQ(hitting_evaluations(runs[2], 5.0), std::nullopt);
  EXPECT_EQ(hitting_evaluations(RunHistory{}, 5.0), std::nullopt);
}

// Hit after 10 evaluations at 25 s / 100 evaluations: 2.5 s; 30 at 12.5 / 100: 3.75 s.
TEST(RuntimeProfileHitting, SecondsAtTheMeanTimePerEvaluation) {
  const std::vector<RunHistory> runs = three_runs();
  EXPECT_EQ(hitting_seconds(runs[0], 5.0), 2.5);
  EXPECT_EQ(hitting_seconds(runs[1], 5.0), 3.75);
  EXPECT_EQ(hitting_seconds(runs[2], 5.0), std::nullopt);
  RunHistory slower = runs[0];
  slower.seconds *= 4.0;
  EXPECT_EQ(hitting_seconds(slower, 5.0), 10.0);
  const RunHistory inconsistent{{{1.0, 2.0}}, 0.0, 1.0};
  EXPECT_THROW(hitting_seconds(inconsistent, 5.0), std::invalid_argument);
}

// Target 5: hits after 10 and 30 evaluations, the third run spends all 100 without one:
// ERT = (10 + 30 + 100) / 2 = 70. Target 100: all hit at the first evaluation, ERT 1.
TEST(RuntimeProfileTargetOutcome, ExpectedRunningTime) {
  const std::vector<RunHistory> runs = three_runs();
  const TargetOutcome outcome = target_outcome(runs, 5.0);
  EXPECT_EQ(outcome.target, 5.0);
  EXPECT_EQ(outcome.successes, 2u);
  EXPECT_EQ(outcome.runs, 3u);
  EXPECT_DOUBLE_EQ(outcome.ert, 70.0);
  EXPECT_DOUBLE_EQ(target_outcome(runs, 100.0).ert, 1.0);
  EXPECT_EQ(target_outcome(runs, 100.0).successes, 3u);
}

TEST(RuntimeProfileTargetOutcome, InfiniteWithoutSuccess) {
  const std::vector<RunHistory> runs = three_runs();
  const TargetOutcome never = target_outcome(runs, 0.5);
  EXPECT_EQ(never.successes, 0u);
  EXPECT_EQ(never.runs, 3u);
  EXPECT_EQ(never.ert, std::numeric_limits<double>::infinity());
  EXPECT_EQ(target_outcome(std::vector<RunHistory>{}, 1.0).ert,
            std::numeric_limits<double>::infinity());
}

// Targets {5, 20} over three runs: 6 pairs. Hits in evaluations: target 5 at 10 and 30; target 20
// at 5, 30 and 20 (run 3's 12 <= 20). Sorted 5, 10, 20, 30, 30.
TEST(RuntimeProfileEcdf, StepsInEvaluations) {
  const std::vector<RunHistory> runs = three_runs();
  const std::vector<double> targets = {5.0, 20.0};
  expect_steps(runtime_ecdf(runs, targets, RuntimeUnit::evaluations),
               {{5.0, 1.0 / 6.0}, {10.0, 2.0 / 6.0}, {20.0, 3.0 / 6.0}, {30.0, 5.0 / 6.0}});
}

// The same pairs in seconds: 5 * 0.25 = 1.25, 10 * 0.25 = 2.5, 20 * 0.125 = 2.5, 30 * 0.125 =
// 3.75 twice. The two 2.5 s hits of different runs make one step.
TEST(RuntimeProfileEcdf, StepsInSecondsMergeEqualTimes) {
  const std::vector<RunHistory> runs = three_runs();
  const std::vector<double> targets = {5.0, 20.0};
  expect_steps(runtime_ecdf(runs, targets, RuntimeUnit::seconds),
               {{1.25, 1.0 / 6.0}, {2.5, 3.0 / 6.0}, {3.75, 5.0 / 6.0}});
}

TEST(RuntimeProfileEcdf, EmptyWhenNothingIsSolved) {
  const std::vector<RunHistory> runs = three_runs();
  const std::vector<double> unreachable = {0.5};
  EXPECT_TRUE(runtime_ecdf(runs, unreachable, RuntimeUnit::evaluations).empty());
  EXPECT_TRUE(runtime_ecdf(runs, std::vector<double>{}, RuntimeUnit::evaluations).empty());
  EXPECT_TRUE(runtime_ecdf(std::vector<RunHistory>{}, unreachable, RuntimeUnit::seconds).empty());
}

TEST(RuntimeProfileBestSoFar, BeforeAtAndAfterImprovements) {
  const RunHistory run = three_runs()[0];
  EXPECT_EQ(best_so_far(run, 0.0), std::nullopt);
  EXPECT_EQ(best_so_far(run, 0.5), std::nullopt);
  EXPECT_EQ(best_so_far(run, 1.0), 50.0);
  EXPECT_EQ(best_so_far(run, 4.9), 50.0);
  EXPECT_EQ(best_so_far(run, 5.0), 20.0);
  EXPECT_EQ(best_so_far(run, 9.0), 20.0);
  EXPECT_EQ(best_so_far(run, 10.0), 4.0);
  EXPECT_EQ(best_so_far(run, 39.0), 4.0);
  EXPECT_EQ(best_so_far(run, 40.0), 1.0);
  EXPECT_EQ(best_so_far(run, 1e6), 1.0);
  EXPECT_EQ(best_so_far(RunHistory{}, 10.0), std::nullopt);
}

// Best-so-far over the three runs, sorted, with type-7 quartiles (h = 2p for three values):
// at 1: 30, 40, 50 -> 35, 40, 45; at 10: 4, 30, 40 -> 17, 30, 35; at 30: 4, 5, 12 -> 4.5, 5, 8.5;
// at 100: 1, 3, 12 -> 2, 3, 7.5. At 0.5 no run has a value, so the point is left out.
TEST(RuntimeProfileConvergenceBand, QuartilesOfBestSoFar) {
  const std::vector<RunHistory> runs = three_runs();
  const std::vector<double> grid = {0.5, 1.0, 10.0, 30.0, 100.0};
  const std::vector<ConvergencePoint> band = convergence_band(runs, grid);
  const std::vector<ConvergencePoint> expected = {{1.0, 35.0, 40.0, 45.0},
                                                  {10.0, 17.0, 30.0, 35.0},
                                                  {30.0, 4.5, 5.0, 8.5},
                                                  {100.0, 2.0, 3.0, 7.5}};
  ASSERT_EQ(band.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE(expected[i].evaluations);
    EXPECT_EQ(band[i].evaluations, expected[i].evaluations);
    EXPECT_DOUBLE_EQ(band[i].q1, expected[i].q1);
    EXPECT_DOUBLE_EQ(band[i].median, expected[i].median);
    EXPECT_DOUBLE_EQ(band[i].q3, expected[i].q3);
  }
}

// A run whose first improvement comes after 5 evaluations has no value at 1: the band there is
// the first run's alone; at 5 both count (20 and 10: q1 12.5, median 15, q3 17.5).
TEST(RuntimeProfileConvergenceBand, OnlyRunsWithAValueCount) {
  const std::vector<RunHistory> runs = {three_runs()[0], {{{5.0, 10.0}}, 100.0, 1.0}};
  const std::vector<double> grid = {1.0, 5.0};
  const std::vector<ConvergencePoint> band = convergence_band(runs, grid);
  ASSERT_EQ(band.size(), 2u);
  EXPECT_DOUBLE_EQ(band[0].q1, 50.0);
  EXPECT_DOUBLE_EQ(band[0].median, 50.0);
  EXPECT_DOUBLE_EQ(band[0].q3, 50.0);
  EXPECT_DOUBLE_EQ(band[1].q1, 12.5);
  EXPECT_DOUBLE_EQ(band[1].median, 15.0);
  EXPECT_DOUBLE_EQ(band[1].q3, 17.5);
}

// round(10^(i/3)): 1, 2.15, 4.64, 10, 21.5, 46.4, 100, 215, 464, 1000.
TEST(RuntimeProfileLogGrid, ThreePointsPerDecade) {
  EXPECT_EQ(log_grid(1000.0, 3), (std::vector<double>{1, 2, 5, 10, 22, 46, 100, 215, 464, 1000}));
  // 10^(i/10) rounds to 1, 1, 2, 2, 3, 3, 4, 5, 6, 8, 10: the repeats go.
  EXPECT_EQ(log_grid(10.0, 10), (std::vector<double>{1, 2, 3, 4, 5, 6, 8, 10}));
  // A budget off the grid still ends it.
  EXPECT_EQ(log_grid(1500.0, 1), (std::vector<double>{1, 10, 100, 1000, 1500}));
  EXPECT_EQ(log_grid(1.0, 5), (std::vector<double>{1}));
}

TEST(RuntimeProfileLogGrid, IntegersIncreasingFromOneToTheBudget) {
  for (double budget : {7.0, 99.0, 1234.0, 50000.0}) {
    for (int per_decade : {1, 4, 10, 40}) {
      SCOPED_TRACE(testing::Message() << budget << ", " << per_decade);
      const std::vector<double> grid = log_grid(budget, per_decade);
      ASSERT_FALSE(grid.empty());
      EXPECT_EQ(grid.front(), 1.0);
      EXPECT_EQ(grid.back(), budget);
      for (double point : grid) EXPECT_EQ(point, std::round(point));
      for (std::size_t i = 1; i < grid.size(); ++i) EXPECT_GT(grid[i], grid[i - 1]);
      // About per_decade points a decade, fewer where rounding merges them.
      EXPECT_LE(grid.size(), static_cast<std::size_t>(per_decade * std::log10(budget)) + 2);
    }
  }
  EXPECT_EQ(log_grid(50000.0, 4).size(), 20u);  // 1 ... 31623 (i = 0..18), then 50000
}

TEST(RuntimeProfileLogGrid, RejectsBadArguments) {
  EXPECT_THROW(log_grid(0.5, 3), std::invalid_argument);
  EXPECT_THROW(log_grid(100.0, 0), std::invalid_argument);
  EXPECT_THROW(log_grid(std::numeric_limits<double>::infinity(), 3), std::invalid_argument);
}

}  // namespace
}  // namespace quadtune::reports
