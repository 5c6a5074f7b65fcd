#include "optimizers/problem.h"

#include <cmath>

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

}  // namespace quadtune
