#include "campaign/tuning_run.h"

#include <memory>

#include "optimizers/test_functions.h"
#include "problems/held_out.h"
#include "problems/problem_registry.h"

namespace quadtune {

TuningRun run_tuning(const Optimizer& optimizer, std::string_view problem_name,
                     const ModelSettings& settings, std::size_t budget, std::uint64_t seed,
                     std::vector<Observer*> observers) {
  std::shared_ptr<const QuadrotorTuningProblem> quadrotor;
  Problem problem;
  if (is_test_function_name(problem_name)) {
    problem = make_test_function(problem_name);
  } else {
    quadrotor = std::make_shared<const QuadrotorTuningProblem>(
        make_quadrotor_problem(problem_name, settings));
    problem = as_generic_problem(quadrotor);
  }
  TuningRun run{minimize(optimizer, problem, {budget, seed, std::move(observers)}), {}};
  if (quadrotor && !run.summary.best_x.empty()) {
    run.extras.generalisation = generalisation(*quadrotor, run.summary.best_x);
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
