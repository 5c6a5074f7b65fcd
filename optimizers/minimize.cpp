#include "quadtune/optimizers/minimize.h"

#include <exception>
#include <stdexcept>

namespace quadtune {
namespace {

// Validates the problem and the pairing, and starts `summary` and the observers.
template <class AnyProblem>
void begin(const Optimizer& optimizer, const AnyProblem& problem, const RunSettings& settings,
           Summary& summary) {
  if (const std::string error = validate(problem); !error.empty())
    throw std::invalid_argument(error);
  if (const std::string error = optimizer.check(problem); !error.empty())
    throw std::invalid_argument(optimizer.name() + ": " + error);
  summary.optimizer = optimizer.name();
  summary.options = optimizer.options();
  summary.problem = problem.name;
  summary.seed = settings.seed;
  summary.budget = settings.budget;
  const RunInfo info{optimizer.name(), problem.name, problem.dimension(), settings.budget,
                     settings.seed};
  for (Observer* o : settings.observers) o->on_begin(info);
}

// Runs the optimizer in `context`: how it ended goes into `summary`, and no numerical failure or
// algorithm's exception escapes.
template <class AnyContext>
void run_guarded(const Optimizer& optimizer, AnyContext& context, std::size_t budget,
                 Summary& summary) {
  try {
    if (budget == 0) throw BudgetExhausted{};
    const Outcome outcome = optimizer.run(context);
    summary.termination = outcome.termination;
    summary.message = outcome.message;
  } catch (const BudgetExhausted&) {
    summary.termination = Termination::kBudgetExhausted;
  } catch (const StopRequested&) {
    summary.termination = Termination::kStoppedByObserver;
  } catch (const ImplementationUnavailable&) {
    throw;
  } catch (const ExternalOptimizerFailed&) {
    throw;
  } catch (const std::exception& e) {
    summary.termination = Termination::kFailed;
    summary.message = e.what();
  }
}

}  // namespace

Summary minimize(const Optimizer& optimizer, const Problem& problem, const RunSettings& settings) {
  if (!optimizer.single_objective())
    throw std::invalid_argument(optimizer.name() + " is a multi-objective optimizer; problem " +
                                problem.name + " has one objective");
  Summary summary;
  begin(optimizer, problem, settings, summary);
  Context context(problem, settings.budget, settings.seed, settings.observers);
  run_guarded(optimizer, context, settings.budget, summary);
  context.fill(summary);
  for (Observer* o : settings.observers) o->on_end(summary);
  return summary;
}

MultiObjectiveSummary minimize(const Optimizer& optimizer, const MultiObjectiveProblem& problem,
                               const RunSettings& settings) {
  if (!optimizer.multi_objective())
    throw std::invalid_argument(
        optimizer.name() + " is a single-objective optimizer; problem " + problem.name +
        " has several objectives (scalarised:" + optimizer.name() + " runs it on weighted ones)");
  MultiObjectiveSummary result;
  begin(optimizer, problem, settings, result.summary);
  MultiObjectiveContext context(problem, settings.budget, settings.seed, settings.observers);
  run_guarded(optimizer, context, settings.budget, result.summary);
  context.fill(result);
  for (Observer* o : settings.observers) o->on_end(result.summary);
  return result;
}

}  // namespace quadtune
