#include "quadtune/optimizers/problem.h"

#include <cmath>
#include <limits>
#include <vector>

namespace quadtune {

std::string validate(const Problem& p) {
  if (p.lower.empty()) return "problem " + p.name + " has dimension 0";
  if (p.lower.size() != p.upper.size())
    return "problem " + p.name + " has bounds of different lengths";
  for (std::size_t i = 0; i < p.lower.size(); ++i)
    if (!(p.lower[i] < p.upper[i]) || !std::isfinite(p.lower[i]) || !std::isfinite(p.upper[i]))
      return "problem " + p.name + " has an empty or infinite box in coordinate " +
             std::to_string(i);
  if (!p.objective) return "problem " + p.name + " has no objective";
  if (!p.residual_groups.empty()) {
    std::size_t total = 0;
    for (std::size_t g : p.residual_groups) total += g;
    if (total != p.residual_count)
      return "problem " + p.name + " has residual groups that do not add up to its residuals";
  }
  if (!p.start.empty()) {
    if (p.start.size() != p.lower.size())
      return "problem " + p.name + " has a start point of the wrong dimension";
    for (std::size_t i = 0; i < p.start.size(); ++i)
      if (!(p.start[i] >= p.lower[i] && p.start[i] <= p.upper[i]))
        return "problem " + p.name + " has a start point outside its box";
  }
  return "";
}

std::vector<double> start_or_centre(const std::vector<double>& start,
                                    const std::vector<double>& lower,
                                    const std::vector<double>& upper) {
  if (!start.empty()) return start;
  std::vector<double> centre;
  for (std::size_t i = 0; i < lower.size(); ++i) centre.push_back(0.5 * (lower[i] + upper[i]));
  return centre;
}

void evaluate_batch(const Problem& problem, const PointSet& points, std::span<double> values) {
  if (problem.batch_objective) {
    problem.batch_objective(points, values);
    return;
  }
  for (std::size_t i = 0; i < points.size(); ++i) values[i] = problem.objective(points[i]);
}

void evaluate_residual_batch(const Problem& problem, const PointSet& points,
                             std::span<const ResidualTarget> targets,
                             std::span<ResidualOutcome> outcomes) {
  if (problem.batch_residuals) {
    problem.batch_residuals(points, targets, outcomes);
    return;
  }
  std::vector<double> r(problem.residual_count);
  for (std::size_t p = 0; p < points.size(); ++p) {
    const ResidualTarget& target = targets[p];
    const bool direct = target.data != nullptr && target.stride == 1;
    const std::span<double> into = direct ? std::span<double>(target.data, r.size()) : r;
    double f = std::numeric_limits<double>::infinity();
    outcomes[p].valid = problem.residuals(points[p], into, f);
    outcomes[p].objective = f;
    if (target.data != nullptr && !direct)
      for (std::size_t i = 0; i < r.size(); ++i) target.data[i * target.stride] = r[i];
  }
}

}  // namespace quadtune
