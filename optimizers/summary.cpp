#include "quadtune/optimizers/summary.h"

namespace quadtune {

const char* termination_name(Termination t) {
  switch (t) {
    case Termination::kConverged:
      return "converged";
    case Termination::kBudgetExhausted:
      return "budget_exhausted";
    case Termination::kStoppedByObserver:
      return "stopped_by_observer";
    case Termination::kFailed:
      return "failed";
  }
  return "failed";
}

}  // namespace quadtune
