#pragma once

// Extension API: an out-of-tree optimizer includes this as <quadtune/optimizers/context.h>
// (docs/optimizers.md).
//
// What an algorithm sees of a run: the problem's box, a budgeted evaluator, its own generator and
// the observers. The budget is counted here, not trusted to each algorithm (pagmo2's
// problem::get_fevals): an algorithm can never evaluate more points than it was given. The best
// point and the best-so-far history are recorded here too, at every improvement, so no algorithm
// has to report them.
//
// When the budget is spent, evaluate() throws BudgetExhausted; when an observer asks to stop, it
// throws StopRequested. Neither derives from std::exception, so an algorithm's own error handling
// cannot swallow them; minimize() catches them and ends the run.

#include <chrono>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/optimizers/observer.h"
#include "quadtune/optimizers/problem.h"
#include "quadtune/optimizers/random.h"
#include "quadtune/optimizers/summary.h"

namespace quadtune {

struct RunInterrupted {};
struct BudgetExhausted : RunInterrupted {};
struct StopRequested : RunInterrupted {};

// An optimizer whose implementation cannot be had in this process (the quadtune tool's module of
// it is missing or does not load, cli/backend_modules.h): an error of the installation, not a
// failed run, so minimize() lets it through and no result is recorded.
struct ImplementationUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An optimizer whose own code failed outside quadtune (a Python exception or a crash in a
// `python:` optimizer's process, optimizers/python_optimizer.h): the user's code has an error to
// fix, not a run to record, so minimize() lets it through and a campaign stops with its line.
struct ExternalOptimizerFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// For adapters of libraries (NLopt, Ceres) whose callbacks must not be unwound by an exception:
// guard() runs a callback body and swallows a RunInterrupted, remembering it; the callback then
// tells the library to stop, and once the library has returned the adapter calls
// rethrow_if_interrupted(), so minimize() sees the interruption as usual.
class InterruptionLatch {
 public:
  template <class Body>
  bool guard(Body&& body) {
    try {
      body();
      return true;
    } catch (const BudgetExhausted&) {
      budget_exhausted_ = true;
    } catch (const StopRequested&) {
      stop_requested_ = true;
    }
    return false;
  }
  bool interrupted() const { return budget_exhausted_ || stop_requested_; }
  void rethrow_if_interrupted() const {
    if (stop_requested_) throw StopRequested{};
    if (budget_exhausted_) throw BudgetExhausted{};
  }

 private:
  bool budget_exhausted_ = false;
  bool stop_requested_ = false;
};

class Context {
 public:
  Context(const Problem& problem, std::size_t budget, std::uint64_t seed,
          std::span<Observer* const> observers);

  const Problem& problem() const { return problem_; }
  std::size_t dimension() const { return problem_.dimension(); }
  const std::vector<double>& lower() const { return problem_.lower; }
  const std::vector<double>& upper() const { return problem_.upper; }
  // The problem's suggested start, or the centre of the box.
  const std::vector<double>& start() const { return start_; }
  Random& random() { return random_; }

  std::size_t budget() const { return budget_; }
  std::size_t evaluations() const { return evaluations_; }
  std::size_t remaining() const { return budget_ - evaluations_; }

  // f(x); counts one evaluation. A NaN objective is recorded as +infinity, so that no algorithm
  // ever compares against NaN.
  double evaluate(std::span<const double> x);
  // f at every point, as one batch (the problem's batch objective). If fewer evaluations remain
  // than points, the first remaining() points are evaluated and recorded, then BudgetExhausted
  // is thrown.
  void evaluate(const PointSet& points, std::span<double> values);
  // The residuals and the true objective at x; counts one evaluation, and records the objective.
  // Returns false where the residuals are undefined.
  bool evaluate_residuals(std::span<const double> x, std::span<double> residuals, double& f);
  // The residuals at every point, as one batch (the problem's batch residuals), counted and
  // recorded point by point as evaluate_residuals would, in order: an observer's stop ends the
  // batch with StopRequested at the point that asked for it (the later points are computed but
  // not recorded), and past the budget the first remaining() points are recorded, then
  // BudgetExhausted is thrown. outcomes[i].objective is the recorded objective (+inf for NaN).
  void evaluate_residuals(const PointSet& points, std::span<const ResidualTarget> targets,
                          std::span<ResidualOutcome> outcomes);
  // Counts and records residual evaluations that the algorithm made itself through the problem,
  // ahead of need (ceres's speculative stencil points, optimizers/ceres_optimizer.h), exactly as
  // evaluate_residuals would have had it made them now: in order, with the same budget and stop.
  void record_residuals(const PointSet& points, std::span<ResidualOutcome> outcomes);

  std::size_t generations() const { return generations_; }  // generations completed

  // The residuals, their Jacobian and the objective at x; counts one evaluation and one gradient
  // evaluation. Returns false where the residuals are undefined.
  bool evaluate_residual_jacobian(std::span<const double> x, std::span<double> residuals,
                                  std::span<double> jacobian, double& f);
  // The objective and its gradient at x; counts one evaluation and one gradient evaluation.
  double evaluate_gradient(std::span<const double> x, std::span<double> gradient);

  void add_gradient_evaluations(std::size_t count) { gradient_evaluations_ += count; }
  void add_restart() { ++restarts_; }
  // Marks the end of a generation (or iteration) for the observers; may throw StopRequested.
  void end_generation();

  double best_f() const { return best_f_; }
  const std::vector<double>& best_x() const { return best_x_; }
  double elapsed_seconds() const;

  // Moves what was recorded into `summary`.
  void fill(Summary& summary);

 private:
  double record(std::span<const double> x, double f);  // returns f, or +inf for NaN
  // One counted evaluation at x: refuses past the budget, records compute()'s objective, and
  // stops when an observer asked to. `with_gradient` also counts a gradient evaluation.
  template <class Compute>
  double counted(std::span<const double> x, bool with_gradient, Compute&& compute) {
    if (remaining() == 0) throw BudgetExhausted{};
    const double objective = compute();
    if (with_gradient) ++gradient_evaluations_;
    const double f = record(x, objective);
    if (stop_requested_) throw StopRequested{};
    return f;
  }
  Progress progress() const;

  const Problem& problem_;
  std::size_t budget_;
  std::size_t evaluations_ = 0;
  std::size_t gradient_evaluations_ = 0;
  std::size_t restarts_ = 0;
  std::size_t generations_ = 0;
  Random random_;
  std::span<Observer* const> observers_;
  std::vector<double> start_;
  std::vector<double> best_x_;
  double best_f_;
  std::vector<HistoryPoint> history_;
  bool stop_requested_ = false;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace quadtune
