#include "quadtune/reports/runtime_profiles.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "quadtune/reports/statistics.h"

namespace quadtune::reports {
namespace {

std::optional<double> hitting_time(const RunHistory& run, double target, RuntimeUnit unit) {
  return unit == RuntimeUnit::evaluations ? hitting_evaluations(run, target)
                                          : hitting_seconds(run, target);
}

}  // namespace

std::optional<double> hitting_evaluations(const RunHistory& run, double target) {
  // best_f decreases along the history, so the first improvement at or below target is the hit.
  const auto hit =
      std::find_if(run.improvements.begin(), run.improvements.end(),
                   [&](const auto& improvement) { return improvement.second <= target; });
  if (hit == run.improvements.end()) return std::nullopt;
  return hit->first;
}

std::optional<double> hitting_seconds(const RunHistory& run, double target) {
  const std::optional<double> evaluations = hitting_evaluations(run, target);
  if (!evaluations) return std::nullopt;
  if (!(run.evaluations > 0.0)) {
    throw std::invalid_argument("hitting_seconds: a run with a hit but no evaluations");
  }
  return *evaluations * (run.seconds / run.evaluations);
}

// ERT = (sum over runs of the evaluations to the hit or, unsuccessful, to the end) / successes
// (Hansen et al. 2021, COCO, section on aRT).
TargetOutcome target_outcome(std::span<const RunHistory> runs, double target) {
  TargetOutcome outcome;
  outcome.target = target;
  outcome.runs = runs.size();
  double spent = 0.0;
  for (const RunHistory& run : runs) {
    const std::optional<double> hit = hitting_evaluations(run, target);
    if (hit) ++outcome.successes;
    spent += hit ? *hit : run.evaluations;
  }
  outcome.ert = outcome.successes > 0 ? spent / static_cast<double>(outcome.successes)
                                      : std::numeric_limits<double>::infinity();
  return outcome;
}

std::vector<EcdfPoint> runtime_ecdf(std::span<const RunHistory> runs,
                                    std::span<const double> targets, RuntimeUnit unit) {
  std::vector<double> hits;
  for (const RunHistory& run : runs) {
    for (double target : targets) {
      if (const std::optional<double> hit = hitting_time(run, target, unit)) hits.push_back(*hit);
    }
  }
  std::sort(hits.begin(), hits.end());
  const auto pairs = static_cast<double>(runs.size() * targets.size());
  std::vector<EcdfPoint> ecdf;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    // One point per distinct time: the last of a run of equal times counts them all.
    if (i + 1 < hits.size() && hits[i + 1] == hits[i]) continue;
    ecdf.push_back({hits[i], static_cast<double>(i + 1) / pairs});
  }
  return ecdf;
}

std::optional<double> best_so_far(const RunHistory& run, double evaluations) {
  const auto after = std::upper_bound(
      run.improvements.begin(), run.improvements.end(), evaluations,
      [](double e, const std::pair<double, double>& improvement) { return e < improvement.first; });
  if (after == run.improvements.begin()) return std::nullopt;
  return std::prev(after)->second;
}

std::vector<ConvergencePoint> convergence_band(std::span<const RunHistory> runs,
                                               std::span<const double> grid) {
  std::vector<ConvergencePoint> band;
  std::vector<double> values;
  for (double evaluations : grid) {
    values.clear();
    for (const RunHistory& run : runs) {
      if (const std::optional<double> best = best_so_far(run, evaluations)) values.push_back(*best);
    }
    if (values.empty()) continue;
    band.push_back({evaluations, quantile(values, 0.25), median(values), quantile(values, 0.75)});
  }
  return band;
}

// round(10^(i / points_per_decade)) for i = 0, 1, ..., up to floor(max_evaluations), which ends it.
std::vector<double> log_grid(double max_evaluations, int points_per_decade) {
  if (!(max_evaluations >= 1.0) || std::isinf(max_evaluations)) {
    throw std::invalid_argument("log_grid: max_evaluations not a finite number >= 1");
  }
  if (points_per_decade < 1) throw std::invalid_argument("log_grid: points_per_decade < 1");
  const double last = std::floor(max_evaluations);
  std::vector<double> grid;
  for (int i = 0;; ++i) {
    const double point = std::round(std::pow(10.0, static_cast<double>(i) / points_per_decade));
    if (point >= last) break;
    if (grid.empty() || point > grid.back()) grid.push_back(point);
  }
  grid.push_back(last);
  return grid;
}

}  // namespace quadtune::reports
