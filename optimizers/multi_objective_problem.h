#pragma once

// The generic multi-objective problem that multi-objective optimizers see, beside the
// single-objective Problem (optimizers/problem.h): a box, a vector objective (every objective
// minimised), optionally a batch form, and optionally the fixed frame its hypervolume is
// measured in. It knows nothing of quadrotors: the quadrotor's (J, effort) problems
// (problems/multi_objective_problems.h) and the test functions (optimizers/mo_test_functions.h)
// are both of this type.

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "quadtune/optimizers/pareto.h"
#include "quadtune/optimizers/problem.h"

namespace quadtune {

struct MultiObjectiveProblem {
  // Writes the objective_count() values of x into f.
  using Objective = std::function<void(std::span<const double> x, std::span<double> f)>;
  // Writes the objectives of points[i] into values[i * objective_count() + k] for every point.
  using BatchObjective = std::function<void(const PointSet& points, std::span<double> values)>;

  std::string name;
  std::vector<std::string> objective_names;  // one per objective, at least two
  std::vector<double> lower;                 // the box; lower[i] < upper[i]
  std::vector<double> upper;
  Objective objective;
  BatchObjective batch_objective;  // optional: defaults to a loop over `objective`
  std::vector<double> start;       // optional suggested start, inside the box
  // The frame of the hypervolume (2 objectives only); without it no hypervolume is recorded.
  std::optional<HypervolumeReference> reference;

  std::size_t dimension() const { return lower.size(); }
  std::size_t objective_count() const { return objective_names.size(); }
};

// An empty string when the problem is usable, or a one-line reason why not.
std::string validate(const MultiObjectiveProblem& problem);

// The batch objective of `problem`, or a loop over its objective when it has none.
void evaluate_batch(const MultiObjectiveProblem& problem, const PointSet& points,
                    std::span<double> values);

}  // namespace quadtune
