#pragma once

// Fixed-target and fixed-budget views of optimizer runs, after COCO (Hansen et al., "COCO: a
// platform for comparing continuous optimizers in a black-box setting", 2021): hitting times,
// the expected running time ERT, runtime ECDFs and best-so-far curves. A run is its history of
// improvements, as in the result record (docs/cli.md).

#include <cstddef>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace quadtune::reports {

struct RunHistory {
  // (evaluations, best_f) at every improvement, evaluations increasing, best_f decreasing.
  std::vector<std::pair<double, double>> improvements;
  double evaluations = 0.0;  // evaluations the run used in all
  double seconds = 0.0;      // its wall time
};

// The evaluations after which the run's best J was first <= target; nullopt if it never was.
std::optional<double> hitting_evaluations(const RunHistory& run, double target);
// The same in seconds, at the run's mean time per evaluation (seconds / evaluations).
std::optional<double> hitting_seconds(const RunHistory& run, double target);

struct TargetOutcome {
  double target = 0.0;
  std::size_t successes = 0;
  std::size_t runs = 0;
  // COCO's expected running time: the evaluations of every run up to its hit (a successful run)
  // or to its end (an unsuccessful one), summed and divided by the successes; +infinity with no
  // success.
  double ert = 0.0;
};
TargetOutcome target_outcome(std::span<const RunHistory> runs, double target);

// One step of an empirical cumulative distribution: fraction of the (run, target) pairs solved
// by budget x.
struct EcdfPoint {
  double x = 0.0;
  double fraction = 0.0;
};

enum class RuntimeUnit { evaluations, seconds };

// The runtime ECDF aggregated over targets: for each (run, target) pair solved, its hitting time
// in the unit, sorted; fraction = (pairs solved by x) / (runs x targets). One point per distinct
// hitting time, ascending; empty when nothing was solved.
std::vector<EcdfPoint> runtime_ecdf(std::span<const RunHistory> runs,
                                    std::span<const double> targets, RuntimeUnit unit);

// The run's best J after the given evaluations (the last improvement at or before them);
// nullopt before its first evaluation.
std::optional<double> best_so_far(const RunHistory& run, double evaluations);

// Median and interquartile band of the best-so-far J over runs at each evaluation count in
// grid, over the runs that have a value there (a point with none is left out).
struct ConvergencePoint {
  double evaluations = 0.0;
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
};
std::vector<ConvergencePoint> convergence_band(std::span<const RunHistory> runs,
                                               std::span<const double> grid);

// A log-spaced evaluation grid from 1 to max_evaluations inclusive, about points_per_decade
// per decade, rounded to integers and without repeats.
std::vector<double> log_grid(double max_evaluations, int points_per_decade);

}  // namespace quadtune::reports
