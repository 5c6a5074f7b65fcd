#include "campaign/tuning_run.h"

#include <iterator>
#include <memory>
#include <string>
#include <utility>

#include "campaign/shared_evaluator.h"
#include "optimizers/test_functions.h"
#include "problems/fitness.h"
#include "problems/held_out.h"
#include "problems/problem_registry.h"

namespace quadtune {
namespace {

// generalisation() (problems/problem_registry.h) with each held-out flight a point of a problem
// flown in the shared lanes: on the scenario, every gain tuned, J over the joint loops, which is
// the J generalisation() computes.
std::vector<std::pair<std::string, double>> generalisation_in_lanes(
    SharedEvaluator& lanes, const QuadrotorTuningProblem& problem, std::span<const double> x) {
  const std::vector<double> gains = problem.full_gains(x);
  const TuningProblemDefinition& tuned = problem.definition();
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& scenario : kGeneralisationScenarios) {
    TuningProblemDefinition flight{"generalisation:" + scenario,
                                   "",
                                   tuned.layout,
                                   {},
                                   {std::begin(kJointFitnessLoops), std::end(kJointFitnessLoops)},
                                   {scenario}};
    const std::string key =
        flight.name + " " + std::to_string(gains.size()) + " " + to_json(problem.settings()).dump();
    const Problem shared =
        lanes.share(key, as_generic_problem(std::make_shared<const QuadrotorTuningProblem>(
                             std::move(flight), problem.settings())));
    out.emplace_back(scenario, shared.objective(gains));
  }
  return out;
}

}  // namespace

bool shares_lanes(std::string_view problem) {
  return !is_test_function_name(problem);
}

TuningRun run_tuning(const Optimizer& optimizer, std::string_view problem_name,
                     const ModelSettings& settings, std::size_t budget, std::uint64_t seed,
                     std::vector<Observer*> observers, SharedEvaluator* lanes) {
  auto [problem, quadrotor] = make_named_problem(problem_name, settings);
  // The same problem with the same settings shares lanes.
  if (lanes)
    problem = lanes->share(std::string(problem_name) + " " + to_json(settings).dump(), problem);
  TuningRun run{minimize(optimizer, problem, {budget, seed, std::move(observers)}), {}};
  if (quadrotor && !run.summary.best_x.empty()) {
    run.extras.generalisation =
        lanes ? generalisation_in_lanes(*lanes, *quadrotor, run.summary.best_x)
              : generalisation(*quadrotor, run.summary.best_x);
    // A run stopped by an observer is abandoned (an interrupted campaign cell, run again on
    // resume): its test would only delay the stop.
    if (run.summary.termination != Termination::kStoppedByObserver)
      run.extras.held_out = held_out_record(*quadrotor, run.summary.best_x);
    run.extras.best_gains = quadrotor->full_gains(run.summary.best_x);
  }
  return run;
}

}  // namespace quadtune
