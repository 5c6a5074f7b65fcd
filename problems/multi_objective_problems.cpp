#include "quadtune/problems/multi_objective_problems.h"

#include <stdexcept>

#include "quadtune/optimizers/test_functions.h"
#include "quadtune/problems/mo_reference.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/problems/quadrotor_batch.h"
#include "quadtune/problems/robust_problem.h"

namespace quadtune {
namespace {

// (J, effort) of one point from its flights' runs: each objective the mean over the flights,
// summed in order (mean_fitness), so that both paths give the same doubles.
void objectives_of(const QuadrotorTuningProblem& problem,
                   std::span<const SimulationResult<double>> runs, std::span<double> f) {
  std::vector<double> j, effort;
  j.reserve(runs.size());
  effort.reserve(runs.size());
  for (const SimulationResult<double>& run : runs) {
    j.push_back(problem.fitness_of(run));
    effort.push_back(run.effort);
  }
  f[0] = mean_fitness(j);
  f[1] = mean_fitness(effort);
}

// The frame of `name`'s hypervolume: the file's, or the rule with J at the gains' lower corner.
HypervolumeReference tradeoff_reference(const QuadrotorTuningProblem& problem,
                                        const std::string& name) {
  if (const auto entry = MultiObjectiveReferences::builtin().find(name)) return entry->reference;
  return fallback_reference(problem(problem.lower_bounds()));
}

}  // namespace

void tradeoff_objectives(const QuadrotorTuningProblem& problem, std::span<const double> x,
                         std::span<double> f) {
  objectives_of(problem, problem.flight_runs(x, /*flight_metrics=*/true), f);
}

void tradeoff_objectives_batch(const QuadrotorTuningProblem& problem, const PointSet& points,
                               std::span<double> values) {
  const std::vector<SimulationResult<double>> runs =
      simulate_problem_batch(problem, points, /*flight_metrics=*/true);
  const std::size_t flights = problem.flights().size();
  for (std::size_t i = 0; i < points.size(); ++i)
    objectives_of(problem, std::span(runs).subspan(i * flights, flights), values.subspan(2 * i, 2));
}

std::string tradeoff_base_problem(std::string_view name) {
  if (!name.starts_with(kMultiObjectivePrefix) || name.size() == kMultiObjectivePrefix.size())
    throw std::invalid_argument("problem '" + std::string(name) +
                                "' is not of the form mo:P, P a quadrotor problem");
  const std::string base(name.substr(kMultiObjectivePrefix.size()));
  if (is_test_function_name(base) || is_multi_objective_problem_name(base))
    throw std::invalid_argument("problem " + std::string(name) +
                                ": mo: takes a quadrotor "
                                "problem (step, step18, loop:..., robust:S1+S2+...), not " +
                                base);
  return base;
}

QuadrotorTuningProblem make_tradeoff_quadrotor_problem(std::string_view name,
                                                       const ModelSettings& settings) {
  const std::string base = tradeoff_base_problem(name);
  if (settings.effort_weight != 0.0)
    throw std::invalid_argument("problem " + std::string(name) +
                                " has the effort as its second objective: leave effort_weight "
                                "at 0");
  try {
    return make_quadrotor_problem(base, settings);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("problem " + std::string(name) + ": " + e.what());
  }
}

MultiObjectiveProblem as_tradeoff_problem(std::shared_ptr<const QuadrotorTuningProblem> problem,
                                          std::string name) {
  MultiObjectiveProblem p;
  p.reference = tradeoff_reference(*problem, name);
  p.name = std::move(name);
  p.objective_names = kTradeoffObjectives;
  p.lower = problem->lower_bounds();
  p.upper = problem->upper_bounds();
  p.objective = [problem](std::span<const double> x, std::span<double> f) {
    tradeoff_objectives(*problem, x, f);
  };
  p.batch_objective = [problem](const PointSet& points, std::span<double> values) {
    tradeoff_objectives_batch(*problem, points, values);
  };
  return p;
}

MultiObjectiveProblem make_multi_objective_problem(std::string_view name,
                                                   const ModelSettings& settings) {
  if (is_mo_test_function_name(name)) return make_mo_test_function(name);
  if (!name.starts_with(kMultiObjectivePrefix))
    throw std::invalid_argument("unknown multi-objective problem '" + std::string(name) +
                                "' (valid: mo:P for a quadrotor problem P, zdt1:N, zdt2:N)");
  return as_tradeoff_problem(std::make_shared<const QuadrotorTuningProblem>(
                                 make_tradeoff_quadrotor_problem(name, settings)),
                             std::string(name));
}

}  // namespace quadtune
