#pragma once

// What the report needs to know of a problem's own cost, declared here so that reports/ never
// includes a problem header (docs/design.md section 2): cli/report_flights.h implements it by
// timing the problem's callbacks a few times. The cost table sets these beside each optimizer's own
// CPU time from its records (reports/costs.h).

#include <cstddef>
#include <optional>
#include <string>

namespace quadtune::reports {

// The evaluation paths of a problem (optimizers/problem.h) whose cost the report counts.
struct EvaluationPaths {
  bool objective = false, batch = false, residual_jacobian = false, gradient = false;
};

// Seconds per point on each path; nullopt where not measured (the problem has no such path, or
// no run used it).
struct PathSeconds {
  std::optional<double> objective, batch, residual_jacobian, gradient;
  std::size_t batch_points = 0;  // the points per batch call of the batch time
};

class EvaluationTimer {
 public:
  virtual ~EvaluationTimer() = default;
  // The CPU seconds per evaluation of `problem` on each of `paths` it has, timed on this thread.
  // Throws std::invalid_argument for a problem it cannot make.
  virtual PathSeconds time(const std::string& problem, const EvaluationPaths& paths) const = 0;
  // What time() measures, for the report's notes: e.g. "thread CPU time, at least 0.2 s a path".
  virtual std::string method() const = 0;
};

}  // namespace quadtune::reports
