#pragma once

// The difference Jacobian of `ceres` (optimizers/ceres_optimizer.h): the stencil's points at x,
// where their residuals go, and the columns from them. Step h_j = relative_step * max(1, |x_j|),
// at most a quarter of the box, as represented ((x_j + h) - x_j). Forward: one point per column,
// x + h_j e_j with h_j pointing into the box, column (r(x + h e_j) - r(x)) / h, a zero column where
// r(x + h e_j) is undefined. Central: two, x + h e_j and x - h e_j, column (r_a - r_b) / 2h; within
// h of a bound x + h e_j and x + 2h e_j (h into the box), (-3 r + 4 r_a - r_b) / 2h; a stencil
// point whose residuals are undefined leaves a one-sided first-order difference, both a zero
// column.
//
// The stencil is one batch, column after column (a_0, b_0, a_1, ...), as the columns taken one
// by one would evaluate it. Each column's first point writes its residuals straight into that
// column of the Jacobian (ResidualTarget with the column count as stride), the second into the
// same column of a buffer of its own; the columns are then finished row by row.

#include <cstddef>
#include <span>
#include <vector>

#include "quadtune/optimizers/problem.h"

namespace quadtune {

class DifferenceJacobian {
 public:
  DifferenceJacobian(std::span<const double> lower, std::span<const double> upper,
                     double relative_step, bool forward, std::size_t residual_count);

  bool forward() const { return forward_; }
  // Stencil points per Jacobian: n forward, 2n central.
  std::size_t size() const { return (forward_ ? 1 : 2) * n_; }

  // The stencil at x, `size()` points of n coordinates, and where their residuals go for a
  // Jacobian (residual_count x n, row-major) at `jacobian`. Valid until the next call.
  const std::vector<double>& stencil(std::span<const double> x, double* jacobian);
  std::span<const ResidualTarget> targets() const { return targets_; }

  // The Jacobian at stencil()'s x from r = r(x) and the stencil's outcomes, its first points'
  // residuals already in `jacobian`. True if every value is finite.
  bool finish(std::span<const double> r, std::span<const ResidualOutcome> outcomes,
              std::span<double> jacobian);

 private:
  struct Column {
    double h = 0.0;         // the step as represented
    bool central = false;   // (central differences) both sides inside the box
    double offset_b = 0.0;  // where the second point lies: -h, or 2h one-sided
  };

  std::vector<double> lower_, upper_;
  double relative_step_;
  bool forward_;
  std::size_t n_, m_;
  std::vector<Column> columns_;
  std::vector<double> stencil_;
  std::vector<ResidualTarget> targets_;
  std::vector<double> second_;  // the second points' residuals (central), m x n
};

// Whether every value is finite; vectorised (a sum of v - v is 0 exactly when every v is).
bool all_finite_values(std::span<const double> values);

}  // namespace quadtune
