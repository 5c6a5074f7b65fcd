#pragma once

// One MultiObjectiveSummary out of every multi-objective run: the Summary of a single-objective
// run (termination, cost, seed, budget; its best point, value and history those of the first
// objective) and what a front adds: the final non-dominated set, and its hypervolume with its
// history against evaluations in the problem's fixed frame.

#include <optional>
#include <string>
#include <vector>

#include "quadtune/optimizers/pareto.h"
#include "quadtune/optimizers/pareto_archive.h"
#include "quadtune/optimizers/summary.h"

namespace quadtune {

struct MultiObjectiveSummary {
  // best_x and best_f are the front's point with the lowest first objective (ties: the lowest
  // second), history the best-so-far first objective at each improvement.
  Summary summary;
  std::vector<std::string> objective_names;
  // The non-dominated set of every evaluated point (optimizers/pareto_archive.h), sorted by the
  // first objective when there are two.
  std::vector<ParetoPoint> front;
  std::optional<HypervolumeReference> reference;  // the problem's, where it has one
  std::optional<double> hypervolume;              // the front's, with a reference
  // (evaluations, hypervolume) at every increase, with a reference; the last is `hypervolume`
  // where it is positive.
  std::vector<HistoryPoint> hypervolume_history;
};

}  // namespace quadtune
