#include "quadtune/optimizers/context.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quadtune {

Context::Context(const Problem& problem, std::size_t budget, std::uint64_t seed,
                 std::span<Observer* const> observers)
    : problem_(problem),
      budget_(budget),
      random_(seed),
      observers_(observers),
      best_f_(std::numeric_limits<double>::infinity()),
      started_(std::chrono::steady_clock::now()) {
  start_ = start_or_centre(problem.start, problem.lower, problem.upper);
}

double Context::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

Progress Context::progress() const {
  return {evaluations_, budget_, generations_, best_f_, elapsed_seconds()};
}

double Context::record(std::span<const double> x, double f) {
  if (std::isnan(f)) f = std::numeric_limits<double>::infinity();
  ++evaluations_;
  if (f < best_f_ || best_x_.empty()) {
    best_f_ = f;
    best_x_.assign(x.begin(), x.end());
    history_.emplace_back(evaluations_, f);
  }
  if (!observers_.empty()) {
    const Progress now = progress();
    for (Observer* o : observers_) stop_requested_ = o->on_evaluation(x, f, now) || stop_requested_;
  }
  return f;
}

double Context::evaluate(std::span<const double> x) {
  return counted(x, false, [&] { return problem_.objective(x); });
}

void Context::evaluate(const PointSet& points, std::span<double> values) {
  const std::size_t fit = std::min(points.size(), remaining());
  if (fit > 0) {
    const PointSet first{points.coordinates.first(fit * points.dimension), points.dimension};
    evaluate_batch(problem_, first, values.first(fit));
    for (std::size_t i = 0; i < fit; ++i) values[i] = record(points[i], values[i]);
  }
  if (fit < points.size()) throw BudgetExhausted{};
  if (stop_requested_) throw StopRequested{};
}

bool Context::evaluate_residuals(std::span<const double> x, std::span<double> residuals,
                                 double& f) {
  bool valid = false;
  f = counted(x, false, [&] {
    double objective = std::numeric_limits<double>::infinity();
    valid = problem_.residuals(x, residuals, objective);
    return objective;
  });
  return valid;
}

void Context::evaluate_residuals(const PointSet& points, std::span<const ResidualTarget> targets,
                                 std::span<ResidualOutcome> outcomes) {
  const std::size_t fit = std::min(points.size(), remaining());
  if (fit > 0) {
    const PointSet first{points.coordinates.first(fit * points.dimension), points.dimension};
    evaluate_residual_batch(problem_, first, targets.first(fit), outcomes.first(fit));
  }
  record_residuals(points, outcomes);
}

void Context::record_residuals(const PointSet& points, std::span<ResidualOutcome> outcomes) {
  const std::size_t fit = std::min(points.size(), remaining());
  for (std::size_t i = 0; i < fit; ++i) {
    outcomes[i].objective = record(points[i], outcomes[i].objective);
    if (stop_requested_) throw StopRequested{};
  }
  if (fit < points.size()) throw BudgetExhausted{};
}

bool Context::evaluate_residual_jacobian(std::span<const double> x, std::span<double> residuals,
                                         std::span<double> jacobian, double& f) {
  bool valid = false;
  f = counted(x, true, [&] {
    double objective = std::numeric_limits<double>::infinity();
    valid = problem_.residual_jacobian(x, residuals, jacobian, objective);
    return objective;
  });
  return valid;
}

double Context::evaluate_gradient(std::span<const double> x, std::span<double> gradient) {
  return counted(x, true, [&] { return problem_.gradient(x, gradient); });
}

void Context::end_generation() {
  ++generations_;
  const Progress now = progress();
  for (Observer* o : observers_) stop_requested_ = o->on_generation(now) || stop_requested_;
  if (stop_requested_) throw StopRequested{};
}

void Context::fill(Summary& s) {
  s.best_x = best_x_;
  s.best_f = best_f_;
  s.evaluations = evaluations_;
  s.gradient_evaluations = gradient_evaluations_;
  s.restarts = restarts_;
  s.generations = generations_;
  s.history = history_;
  s.wall_seconds = elapsed_seconds();
}

}  // namespace quadtune
