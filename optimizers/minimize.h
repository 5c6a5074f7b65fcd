#pragma once

// Runs one optimizer on one problem under a budget and a seed, and returns its Summary (or, on a
// multi-objective problem, its MultiObjectiveSummary).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "quadtune/optimizers/multi_objective_problem.h"
#include "quadtune/optimizers/multi_objective_summary.h"
#include "quadtune/optimizers/observer.h"
#include "quadtune/optimizers/optimizer.h"
#include "quadtune/optimizers/problem.h"
#include "quadtune/optimizers/summary.h"

namespace quadtune {

struct RunSettings {
  std::size_t budget = 1000;  // objective evaluations, finite differences included
  std::uint64_t seed = 1;
  std::vector<Observer*> observers;  // not owned
};

// Never throws for a numerical failure or an algorithm's exception: the Summary says kFailed,
// with the best point seen. Throws std::invalid_argument for an invalid problem, or one the
// optimizer cannot run on (Optimizer::check), and lets ImplementationUnavailable and
// ExternalOptimizerFailed through (optimizers/context.h).
Summary minimize(const Optimizer& optimizer, const Problem& problem, const RunSettings& settings);

// The same on a multi-objective problem, with the same budgets, seeds, observers and
// terminations; throws std::invalid_argument also for an optimizer that is not multi-objective.
MultiObjectiveSummary minimize(const Optimizer& optimizer, const MultiObjectiveProblem& problem,
                               const RunSettings& settings);

}  // namespace quadtune
