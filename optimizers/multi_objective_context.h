#pragma once

// Extension API: an out-of-tree optimizer includes this as
// <quadtune/optimizers/multi_objective_context.h> (docs/optimizers.md).
//
// What a multi-objective algorithm sees of a run, as Context (optimizers/context.h) is for a
// single-objective one: the problem's box, a budgeted vector evaluator, its own generator and the
// observers. The budget is counted here, exactly as there: evaluate() throws BudgetExhausted
// when it is spent (a batch first evaluates the points that fit) and StopRequested when an
// observer asks to stop. Every evaluated point enters the run's archive (the non-dominated set),
// and with the problem's hypervolume reference the hypervolume is recorded at every increase, so
// no algorithm has to report its front.
//
// Observers see each evaluation with the first objective as its value, and Progress::best_f is
// the best first objective so far.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "quadtune/optimizers/context.h"
#include "quadtune/optimizers/multi_objective_problem.h"
#include "quadtune/optimizers/multi_objective_summary.h"
#include "quadtune/optimizers/observer.h"
#include "quadtune/optimizers/pareto_archive.h"
#include "quadtune/optimizers/random.h"

namespace quadtune {

class MultiObjectiveContext {
 public:
  MultiObjectiveContext(const MultiObjectiveProblem& problem, std::size_t budget,
                        std::uint64_t seed, std::span<Observer* const> observers);

  const MultiObjectiveProblem& problem() const { return problem_; }
  std::size_t dimension() const { return problem_.dimension(); }
  std::size_t objective_count() const { return problem_.objective_count(); }
  const std::vector<double>& lower() const { return problem_.lower; }
  const std::vector<double>& upper() const { return problem_.upper; }
  // The problem's suggested start, or the centre of the box.
  const std::vector<double>& start() const { return start_; }
  Random& random() { return random_; }

  std::size_t budget() const { return budget_; }
  std::size_t evaluations() const { return evaluations_; }
  std::size_t remaining() const { return budget_ - evaluations_; }
  std::size_t generations() const { return generations_; }

  // The objectives at x into f (objective_count() values); counts one evaluation. A NaN
  // objective is recorded, and returned, as +infinity.
  void evaluate(std::span<const double> x, std::span<double> f);
  // The objectives of every point as one batch (values[i * objective_count() + k]). If fewer
  // evaluations remain than points, the first remaining() points are evaluated and recorded, then
  // BudgetExhausted is thrown.
  void evaluate(const PointSet& points, std::span<double> values);

  void add_restart() { ++restarts_; }
  // Marks the end of a generation for the observers; may throw StopRequested.
  void end_generation();

  const ParetoArchive& archive() const { return archive_; }
  double elapsed_seconds() const;

  // Moves what was recorded into `summary`.
  void fill(MultiObjectiveSummary& summary);

 private:
  void record(std::span<const double> x, std::span<double> f);  // NaN becomes +inf in f
  Progress progress() const;

  const MultiObjectiveProblem& problem_;
  std::size_t budget_;
  std::size_t evaluations_ = 0;
  std::size_t restarts_ = 0;
  std::size_t generations_ = 0;
  Random random_;
  std::span<Observer* const> observers_;
  std::vector<double> start_;
  ParetoArchive archive_;
  double best_first_;  // the best first objective so far, and its history
  std::vector<HistoryPoint> history_;
  double hypervolume_ = 0.0;
  std::vector<HistoryPoint> hypervolume_history_;
  bool stop_requested_ = false;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace quadtune
