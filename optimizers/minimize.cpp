#include "optimizers/minimize.h"

#include <exception>
#include <stdexcept>

namespace quadtune {

Summary minimize(const Optimizer& optimizer, const Problem& problem, const RunSettings& settings) {
  if (const std::string error = validate(problem); !error.empty())
    throw std::invalid_argument(error);
  if (const std::string error = optimizer.check(problem); !error.empty())
    throw std::invalid_argument(optimizer.name() + ": " + error);
  Summary summary;
  summary.optimizer = optimizer.name();
  summary.options = optimizer.options();
  summary.problem = problem.name;
  summary.seed = settings.seed;
  summary.budget = settings.budget;

  const RunInfo info{optimizer.name(), problem.name, problem.dimension(), settings.budget,
                     settings.seed};
  for (Observer* o : settings.observers) o->on_begin(info);

  Context context(problem, settings.budget, settings.seed, settings.observers);
  try {
    if (settings.budget == 0) throw BudgetExhausted{};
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
  context.fill(summary);
  for (Observer* o : settings.observers) o->on_end(summary);
  return summary;
}

}  // namespace quadtune
