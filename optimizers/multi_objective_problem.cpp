#include "quadtune/optimizers/multi_objective_problem.h"

namespace quadtune {

std::string validate(const MultiObjectiveProblem& p) {
  // The box and start are checked as a single-objective problem's are.
  Problem box;
  box.name = p.name;
  box.lower = p.lower;
  box.upper = p.upper;
  box.start = p.start;
  box.objective = [](std::span<const double>) { return 0.0; };
  if (const std::string error = validate(box); !error.empty()) return error;
  if (p.objective_count() < 2)
    return "problem " + p.name + " has fewer than 2 objectives, so it is not multi-objective";
  if (!p.objective) return "problem " + p.name + " has no objective";
  if (p.reference) {
    if (p.objective_count() != 2)
      return "problem " + p.name + " has a hypervolume reference but not 2 objectives";
    if (const std::string error = p.reference->validate(); !error.empty())
      return "problem " + p.name + ": " + error;
  }
  return "";
}

void evaluate_batch(const MultiObjectiveProblem& problem, const PointSet& points,
                    std::span<double> values) {
  if (problem.batch_objective) {
    problem.batch_objective(points, values);
    return;
  }
  const std::size_t m = problem.objective_count();
  for (std::size_t i = 0; i < points.size(); ++i)
    problem.objective(points[i], values.subspan(i * m, m));
}

}  // namespace quadtune
