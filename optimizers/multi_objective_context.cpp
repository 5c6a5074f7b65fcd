#include "quadtune/optimizers/multi_objective_context.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quadtune {

MultiObjectiveContext::MultiObjectiveContext(const MultiObjectiveProblem& problem,
                                             std::size_t budget, std::uint64_t seed,
                                             std::span<Observer* const> observers)
    : problem_(problem),
      budget_(budget),
      random_(seed),
      observers_(observers),
      archive_(problem.objective_count()),
      best_first_(std::numeric_limits<double>::infinity()),
      started_(std::chrono::steady_clock::now()) {
  start_ = start_or_centre(problem.start, problem.lower, problem.upper);
}

double MultiObjectiveContext::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

Progress MultiObjectiveContext::progress() const {
  return {evaluations_, budget_, generations_, best_first_, elapsed_seconds()};
}

void MultiObjectiveContext::record(std::span<const double> x, std::span<double> f) {
  for (double& v : f)
    if (std::isnan(v)) v = std::numeric_limits<double>::infinity();
  ++evaluations_;
  if (f[0] < best_first_ || history_.empty()) {
    best_first_ = f[0];
    history_.emplace_back(evaluations_, f[0]);
  }
  if (archive_.insert(x, f, evaluations_) && problem_.reference) {
    const double volume = archive_.hypervolume(*problem_.reference);
    if (volume > hypervolume_) {
      hypervolume_ = volume;
      hypervolume_history_.emplace_back(evaluations_, volume);
    }
  }
  if (!observers_.empty()) {
    const Progress now = progress();
    for (Observer* o : observers_)
      stop_requested_ = o->on_evaluation(x, f[0], now) || stop_requested_;
  }
}

void MultiObjectiveContext::evaluate(std::span<const double> x, std::span<double> f) {
  if (remaining() == 0) throw BudgetExhausted{};
  problem_.objective(x, f);
  record(x, f);
  if (stop_requested_) throw StopRequested{};
}

void MultiObjectiveContext::evaluate(const PointSet& points, std::span<double> values) {
  const std::size_t m = objective_count();
  const std::size_t fit = std::min(points.size(), remaining());
  if (fit > 0) {
    const PointSet first{points.coordinates.first(fit * points.dimension), points.dimension};
    evaluate_batch(problem_, first, values.first(fit * m));
    for (std::size_t i = 0; i < fit; ++i) record(points[i], values.subspan(i * m, m));
  }
  if (fit < points.size()) throw BudgetExhausted{};
  if (stop_requested_) throw StopRequested{};
}

void MultiObjectiveContext::end_generation() {
  ++generations_;
  const Progress now = progress();
  for (Observer* o : observers_) stop_requested_ = o->on_generation(now) || stop_requested_;
  if (stop_requested_) throw StopRequested{};
}

void MultiObjectiveContext::fill(MultiObjectiveSummary& s) {
  s.objective_names = problem_.objective_names;
  s.front = archive_.points();
  s.reference = problem_.reference;
  s.summary.evaluations = evaluations_;
  s.summary.restarts = restarts_;
  s.summary.generations = generations_;
  s.summary.history = history_;
  s.summary.wall_seconds = elapsed_seconds();
  if (problem_.reference) {
    s.hypervolume = hypervolume_;
    s.hypervolume_history = hypervolume_history_;
  }
  // The front's point with the lowest first objective, the lowest second among equals.
  const ParetoPoint* best = nullptr;
  for (const ParetoPoint& p : s.front)
    if (!best || p.f[0] < best->f[0] ||
        (p.f[0] == best->f[0] && std::lexicographical_compare(p.f.begin() + 1, p.f.end(),
                                                              best->f.begin() + 1, best->f.end())))
      best = &p;
  if (best) {
    s.summary.best_x = best->x;
    s.summary.best_f = best->f[0];
  }
}

}  // namespace quadtune
