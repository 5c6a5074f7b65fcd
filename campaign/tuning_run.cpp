#include "campaign/tuning_run.h"

#include <iterator>
#include <memory>
#include <string>
#include <utility>

#include "campaign/multi_objective_record.h"
#include "campaign/shared_evaluator.h"
#include "optimizers/mo_test_functions.h"
#include "optimizers/test_functions.h"
#include "problems/fitness.h"
#include "problems/held_out.h"
#include "problems/mo_reference.h"
#include "problems/multi_objective_problems.h"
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

// A multi-objective run: the optimizer on mo:P (or a test function), then the record's `mo`
// field, with the held-out test of the front's three points for a quadrotor problem, and the
// first objective's generalisation scores and held-out test as in a single-objective record.
TuningRun run_multi_objective_tuning(const Optimizer& optimizer, std::string_view problem_name,
                                     const ModelSettings& settings, std::size_t budget,
                                     std::uint64_t seed, std::vector<Observer*> observers) {
  std::shared_ptr<const QuadrotorTuningProblem> quadrotor;
  MultiObjectiveProblem problem;
  std::optional<int> function_id;
  if (is_mo_test_function_name(problem_name)) {
    problem = make_mo_test_function(problem_name);
  } else {
    quadrotor = std::make_shared<const QuadrotorTuningProblem>(
        make_tradeoff_quadrotor_problem(problem_name, settings));
    problem = as_tradeoff_problem(quadrotor, std::string(problem_name));
    if (const auto entry = MultiObjectiveReferences::builtin().find(problem_name))
      function_id = entry->function_id;
  }
  const MultiObjectiveSummary result =
      minimize(optimizer, problem, {budget, seed, std::move(observers)});
  TuningRun run{result.summary, {}};
  // A run stopped by an observer is abandoned: its tests would only delay the stop.
  const bool test = quadrotor && result.summary.termination != Termination::kStoppedByObserver;
  PointExtrasOf extras;
  if (test)
    extras = [&](const std::vector<double>& x) {
      return PointExtras{
          quadrotor->full_gains(x),
          to_json(held_out_test(quadrotor->settings(), test_set(), quadrotor->loop_gains(x)))};
    };
  run.extras.multi_objective = multi_objective_record(result, extras, function_id);
  if (quadrotor && !run.summary.best_x.empty()) {
    run.extras.generalisation = generalisation(*quadrotor, run.summary.best_x);
    run.extras.best_gains = quadrotor->full_gains(run.summary.best_x);
    // best_x's test: the best_J point's where that is best_x (it is chosen inside the frame, so
    // it is not when the lowest J lies beyond the nadir's effort), else flown here.
    const nlohmann::ordered_json& points = run.extras.multi_objective["points"];
    if (test && points.contains("best_J") && points["best_J"]["x"] == run.summary.best_x &&
        points["best_J"].contains("held_out"))
      run.extras.held_out = points["best_J"]["held_out"];
    else if (test)
      run.extras.held_out = extras(run.summary.best_x).held_out;
  }
  return run;
}

}  // namespace

bool shares_lanes(std::string_view problem) {
  // A multi-objective cell evaluates whole generations (or a scalarised optimizer's) itself and
  // runs on a core of its own.
  return !is_test_function_name(problem) && !is_multi_objective_problem_name(problem);
}

TuningRun run_tuning(const Optimizer& optimizer, std::string_view problem_name,
                     const ModelSettings& settings, std::size_t budget, std::uint64_t seed,
                     std::vector<Observer*> observers, SharedEvaluator* lanes) {
  if (is_multi_objective_problem_name(problem_name))
    return run_multi_objective_tuning(optimizer, problem_name, settings, budget, seed,
                                      std::move(observers));
  std::shared_ptr<const QuadrotorTuningProblem> quadrotor;
  Problem problem;
  if (is_test_function_name(problem_name)) {
    problem = make_test_function(problem_name);
  } else {
    quadrotor = std::make_shared<const QuadrotorTuningProblem>(
        make_quadrotor_problem(problem_name, settings));
    problem = as_generic_problem(quadrotor);
  }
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
      run.extras.held_out = to_json(held_out_test(quadrotor->settings(), test_set(),
                                                  quadrotor->loop_gains(run.summary.best_x)));
    run.extras.best_gains = quadrotor->full_gains(run.summary.best_x);
  }
  return run;
}

}  // namespace quadtune
