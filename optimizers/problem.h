#pragma once

// Extension API: an out-of-tree optimizer includes this as <quadtune/optimizers/problem.h>
// (docs/optimizers.md).
//
// The generic problem every optimizer sees (docs/design.md section 2): a box, an objective,
// optionally a batch objective, a residual vector and a suggested start. It knows nothing of
// quadrotors, so the same algorithms run on sphere, Rastrigin, the quadrotor or a user's own
// problem.

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace quadtune {

// `count` points of `dimension` coordinates each, stored one after another.
struct PointSet {
  std::span<const double> coordinates;
  std::size_t dimension = 0;

  std::size_t size() const { return dimension == 0 ? 0 : coordinates.size() / dimension; }
  std::span<const double> operator[](std::size_t i) const {
    return coordinates.subspan(i * dimension, dimension);
  }
};

// Where one point's residuals go in a batch (Problem::batch_residuals): residual i at
// data[i * stride]. Stride 1 puts them one after another; a Jacobian's column count puts them in
// a column of a row-major Jacobian (so a difference Jacobian needs no buffer of its own). No data:
// the point's objective only.
struct ResidualTarget {
  double* data = nullptr;
  std::size_t stride = 1;
};

// What Problem::residuals returns besides the residuals: the true objective, and whether the
// residuals are defined.
struct ResidualOutcome {
  double objective = 0.0;
  bool valid = false;
};

struct Problem {
  using Objective = std::function<double(std::span<const double> x)>;
  // Writes f(points[i]) into values[i] for every point; values.size() == points.size().
  using BatchObjective = std::function<void(const PointSet& points, std::span<double> values)>;
  // Fills `residuals` (residual_count values) at x and returns the true objective at x. Returns
  // false where the residuals are undefined (a diverged simulation); the objective is still set.
  using Residuals = std::function<bool(std::span<const double> x, std::span<double> residuals,
                                       double& objective)>;
  // Residuals for every point: targets[i] receives points[i]'s residuals (unless its data is
  // null) and outcomes[i] its objective and validity, each exactly what Residuals gives that point
  // alone; targets.size() == outcomes.size() == points.size().
  using BatchResiduals =
      std::function<void(const PointSet& points, std::span<const ResidualTarget> targets,
                         std::span<ResidualOutcome> outcomes)>;
  // As Residuals, and also the Jacobian d residual_i / d x_j, row-major (residual_count rows of
  // dimension() values).
  using ResidualJacobian =
      std::function<bool(std::span<const double> x, std::span<double> residuals,
                         std::span<double> jacobian, double& objective)>;
  // Writes the gradient of the objective at x (dimension() values) and returns the objective.
  using Gradient = std::function<double(std::span<const double> x, std::span<double> gradient)>;

  std::string name;
  std::vector<double> lower;  // the box; lower[i] < upper[i]
  std::vector<double> upper;
  Objective objective;
  BatchObjective batch_objective;      // optional: defaults to a loop over `objective`
  std::size_t residual_count = 0;      // 0 when there is no residual form
  Residuals residuals;                 // optional
  BatchResiduals batch_residuals;      // optional: defaults to a loop over `residuals`
  ResidualJacobian residual_jacobian;  // optional: exact derivatives of the residuals
  // How the residuals make the objective. Empty: f = sum_i r_i^2. Otherwise the sizes of
  // consecutive groups (adding up to residual_count) with f = sum_g ||r_g||, as the quadrotor's
  // J = sum_i J_i is (away from divergence).
  std::vector<std::size_t> residual_groups;
  Gradient gradient;          // optional: exact gradient of the objective
  std::vector<double> start;  // optional suggested start, inside the box
  // How many points a batch evaluates for about the cost of one (the quadrotor's SIMD lanes, 8
  // with AVX-512): an optimizer may fill them with points it will likely need next. 1 where that
  // is not so, or where others fill the lanes (a campaign's shared evaluator).
  std::size_t lanes = 1;

  std::size_t dimension() const { return lower.size(); }
  bool has_residuals() const { return residual_count > 0 && static_cast<bool>(residuals); }
  bool has_residual_jacobian() const {
    return has_residuals() && static_cast<bool>(residual_jacobian);
  }
  bool has_gradient() const { return static_cast<bool>(gradient); }
};

// An empty string when the problem is usable, or a one-line reason why not.
std::string validate(const Problem& problem);

// `start` where it is given, or the centre of the box [lower, upper].
std::vector<double> start_or_centre(const std::vector<double>& start,
                                    const std::vector<double>& lower,
                                    const std::vector<double>& upper);

// The batch objective of `problem`, or a loop over its objective when it has none.
void evaluate_batch(const Problem& problem, const PointSet& points, std::span<double> values);

// The batch residuals of `problem`, or a loop over its residuals when it has none.
// Precondition: problem.has_residuals().
void evaluate_residual_batch(const Problem& problem, const PointSet& points,
                             std::span<const ResidualTarget> targets,
                             std::span<ResidualOutcome> outcomes);

}  // namespace quadtune
