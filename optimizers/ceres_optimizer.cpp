#include "optimizers/ceres_optimizer.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "optimizers/population.h"

namespace quadtune {

namespace {

// The bounds Ceres puts on its trust region radius (Solver::Options).
constexpr double kMinTrustRegionRadius = 1e-32;
constexpr double kMaxTrustRegionRadius = 1e16;

bool all_finite(std::span<const double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// One point's residuals as the problem gives them (unweighted), with their Jacobian where it was
// computed (row-major, residuals x dimension).
struct PointResiduals {
  std::vector<double> x;
  std::vector<double> residuals;
  std::vector<double> jacobian;
  bool valid = false;  // the residuals are defined (the simulation did not diverge)
  bool has_jacobian = false;
  bool set = false;

  bool at(std::span<const double> point) const {
    return set && std::equal(x.begin(), x.end(), point.begin(), point.end());
  }
};

// Every residual evaluation of a run, counted through the context. The last point evaluated
// and the last point differentiated are kept, so that Ceres asking again for a point it has just
// seen (the Jacobian at an accepted trial point, or a new solve's first point) costs nothing.
// The methods throw RunInterrupted like the context; the callbacks catch it.
class CountedResiduals {
 public:
  CountedResiduals(Context& context, CeresDerivatives derivatives, double relative_step,
                   bool forward)
      : context_(context),
        derivatives_(derivatives),
        relative_step_(relative_step),
        forward_(forward && derivatives == CeresDerivatives::kDifferences),
        n_(context.dimension()),
        m_(context.problem().residual_count) {
    for (PointResiduals* p : {&last_, &last_jacobian_}) {
      p->x.resize(n_);
      p->residuals.resize(m_);
    }
    last_jacobian_.jacobian.resize(m_ * n_);
    probe_x_.resize(n_);
    probe_a_.resize(m_);
    probe_b_.resize(m_);
  }

  bool exact() const { return derivatives_ == CeresDerivatives::kExact; }
  const Context& context() const { return context_; }
  // Exact Jacobians that were not finite, and were taken by differences instead.
  std::size_t replaced_jacobians() const { return replaced_jacobians_; }

  // The residuals at x if they are at hand (evaluated, completely), else nullptr.
  const PointResiduals* known(std::span<const double> x) const {
    if (last_jacobian_.at(x)) return &last_jacobian_;
    if (last_.at(x)) return &last_;
    return nullptr;
  }

  // The evaluations that with_jacobian(x) would make now.
  std::size_t jacobian_cost(std::span<const double> x) const {
    if (last_jacobian_.at(x)) return 0;
    if (exact()) return 1;
    return stencil_cost() + (last_.at(x) ? 0 : 1);
  }
  // What the first Jacobian at a new point costs, its residuals included.
  std::size_t new_point_jacobian_cost() const { return exact() ? 1 : stencil_cost() + 1; }
  // The evaluations of a difference Jacobian beyond the point's own: n forward, 2n central.
  std::size_t stencil_cost() const { return forward_ ? n_ : 2 * n_; }

  // The residuals at x: one counted evaluation unless x was the last point seen.
  const PointResiduals& residuals(std::span<const double> x) {
    if (const PointResiduals* p = known(x)) return *p;
    last_.set = false;
    std::copy(x.begin(), x.end(), last_.x.begin());
    double f = 0.0;
    last_.valid = context_.evaluate_residuals(x, last_.residuals, f) && all_finite(last_.residuals);
    last_.set = true;
    return last_;
  }

  // The residuals and their Jacobian at x (no Jacobian when the residuals are undefined there).
  // Throws BudgetExhausted, before evaluating anything, when the remaining budget cannot pay for
  // the whole Jacobian.
  const PointResiduals& with_jacobian(std::span<const double> x) {
    if (last_jacobian_.at(x)) return last_jacobian_;
    if (context_.remaining() < jacobian_cost(x)) throw BudgetExhausted{};
    PointResiduals& out = last_jacobian_;
    out.set = false;
    std::copy(x.begin(), x.end(), out.x.begin());
    bool differences = !exact();
    if (exact()) {
      double f = 0.0;
      out.valid = context_.evaluate_residual_jacobian(x, out.residuals, out.jacobian, f) &&
                  all_finite(out.residuals);
      // A Jacobian with non-finite entries (say a Jet through sqrt at 0) is replaced by
      // differences, if the budget can pay for them.
      if (out.valid && !all_finite(out.jacobian)) {
        if (context_.remaining() < stencil_cost()) throw BudgetExhausted{};
        differences = true;
        ++replaced_jacobians_;
      }
    } else {
      const PointResiduals& base = residuals(x);
      out.valid = base.valid;
      std::copy(base.residuals.begin(), base.residuals.end(), out.residuals.begin());
    }
    if (out.valid && differences) {
      for (std::size_t j = 0; j < n_; ++j) difference_column(out, j);
      out.valid = all_finite(out.jacobian);
    }
    out.has_jacobian = out.valid;
    out.set = true;
    return out;
  }

 private:
  // Column j of out.jacobian by differences of the residuals: one evaluation forward, two
  // central.
  void difference_column(PointResiduals& out, std::size_t j) {
    const double xj = out.x[j];
    const double lower = context_.lower()[j], upper = context_.upper()[j];
    const double step =
        std::min(relative_step_ * std::max(1.0, std::abs(xj)), 0.25 * (upper - lower));
    if (forward_) {
      forward_column(out, j, xj + step <= upper ? step : -step);
      return;
    }
    // +1: central (x + h, x - h); otherwise one-sided towards `direction` (x + s h, x + 2 s h).
    const bool central = xj + step <= upper && xj - step >= lower;
    const double direction = central || xj + step <= upper ? 1.0 : -1.0;
    const double h = (xj + direction * step) - xj;  // the step as represented
    const double offset_b = central ? -h : 2.0 * h;
    std::copy(out.x.begin(), out.x.end(), probe_x_.begin());
    probe_x_[j] = xj + h;
    double f = 0.0;
    const bool valid_a = context_.evaluate_residuals(probe_x_, probe_a_, f) && all_finite(probe_a_);
    probe_x_[j] = xj + offset_b;
    const bool valid_b = context_.evaluate_residuals(probe_x_, probe_b_, f) && all_finite(probe_b_);
    const std::vector<double>& r = out.residuals;
    for (std::size_t i = 0; i < m_; ++i) {
      double d = 0.0;
      if (central && valid_a && valid_b)
        d = (probe_a_[i] - probe_b_[i]) / (2.0 * h);
      else if (!central && valid_a && valid_b)
        d = (-3.0 * r[i] + 4.0 * probe_a_[i] - probe_b_[i]) / (2.0 * h);
      else if (valid_a)
        d = (probe_a_[i] - r[i]) / h;
      else if (central && valid_b)
        d = (r[i] - probe_b_[i]) / h;
      out.jacobian[i * n_ + j] = d;
    }
  }

  // (r(x + h e_j) - r(x)) / h, h pointing into the box; a zero column where r(x + h e_j) is
  // undefined.
  void forward_column(PointResiduals& out, std::size_t j, double step) {
    const double xj = out.x[j];
    const double h = (xj + step) - xj;  // the step as represented
    std::copy(out.x.begin(), out.x.end(), probe_x_.begin());
    probe_x_[j] = xj + h;
    double f = 0.0;
    const bool valid = context_.evaluate_residuals(probe_x_, probe_a_, f) && all_finite(probe_a_);
    for (std::size_t i = 0; i < m_; ++i)
      out.jacobian[i * n_ + j] = valid ? (probe_a_[i] - out.residuals[i]) / h : 0.0;
  }

  Context& context_;
  CeresDerivatives derivatives_;
  double relative_step_;
  bool forward_;  // forward differences (else central)
  std::size_t n_, m_;
  std::size_t replaced_jacobians_ = 0;
  PointResiduals last_, last_jacobian_;
  std::vector<double> probe_x_, probe_a_, probe_b_;
};

// The scale of each residual group: 1, or with IRLS 1/sqrt(2 ||r_g||) at the weighting point.
class GroupScales {
 public:
  GroupScales(const std::vector<std::size_t>& groups, std::size_t residual_count) {
    if (groups.empty()) {
      ends_.push_back(residual_count);
    } else {
      std::size_t end = 0;
      for (std::size_t size : groups) ends_.push_back(end += size);
    }
    scales_.assign(ends_.size(), 1.0);
  }

  // Weights 1/(2 ||r_g||) on ||r_g||^2, from the residuals r at the current point. A norm is
  // floored at 1e-12 of their sum, so a group that is already (almost) zero gets a large but
  // finite weight.
  void reweight(std::span<const double> r) {
    std::vector<double> norms(ends_.size());
    double total = 0.0;
    for (std::size_t g = 0, begin = 0; g < ends_.size(); begin = ends_[g++]) {
      double sum = 0.0;
      for (std::size_t i = begin; i < ends_[g]; ++i) sum += r[i] * r[i];
      total += norms[g] = std::sqrt(sum);
    }
    const double floor = std::max(1e-12 * total, std::numeric_limits<double>::min());
    for (std::size_t g = 0; g < ends_.size(); ++g)
      scales_[g] = 1.0 / std::sqrt(2.0 * std::max(norms[g], floor));
  }

  // out = scale * in, group by group, `width` values per residual.
  void apply(std::span<const double> in, double* out, std::size_t width) const {
    for (std::size_t g = 0, begin = 0; g < ends_.size(); begin = ends_[g++])
      for (std::size_t i = begin * width; i < ends_[g] * width; ++i) out[i] = scales_[g] * in[i];
  }

 private:
  std::vector<std::size_t> ends_;
  std::vector<double> scales_;
};

// The problem's residuals as one Ceres residual block on one parameter block. Returns false
// where the residuals are undefined.
//
// Interruptions never reach Ceres as a failed Jacobian (which Ceres treats as fatal, and logs):
// after a trial point's residuals, the run stops as budget exhausted if the remaining budget could
// not pay for the Jacobian there, so Ceres never asks for one it cannot have; and a Jacobian
// interrupted by an observer's stop is answered with the point's known residuals and a zero
// Jacobian. Either way Ceres then runs the iteration callback, which aborts.
class ResidualBlock final : public ceres::CostFunction {
 public:
  ResidualBlock(CountedResiduals& residuals, const GroupScales& scales, InterruptionLatch& latch,
                std::size_t n, std::size_t m)
      : residuals_(residuals), scales_(scales), latch_(latch), n_(n) {
    set_num_residuals(static_cast<int>(m));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(n));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const std::span<const double> x(parameters[0], n_);
    double* jacobian = jacobians != nullptr ? jacobians[0] : nullptr;
    bool valid = false;
    const bool completed = !latch_.interrupted() && latch_.guard([&] {
      if (jacobian == nullptr) {
        valid = write(residuals_.residuals(x), residuals, nullptr);
        if (residuals_.context().remaining() < residuals_.jacobian_cost(x)) throw BudgetExhausted{};
      } else {
        valid = write(residuals_.with_jacobian(x), residuals, jacobian);
      }
    });
    if (completed || jacobian == nullptr) return completed && valid;
    const PointResiduals* known = residuals_.known(x);
    if (known == nullptr || !write(*known, residuals, nullptr)) return false;
    std::fill(jacobian, jacobian + static_cast<std::size_t>(num_residuals()) * n_, 0.0);
    return true;
  }

 private:
  // The scaled residuals (and Jacobian) of p into Ceres' arrays; false if they are undefined.
  bool write(const PointResiduals& p, double* residuals, double* jacobian) const {
    if (!p.valid) return false;
    scales_.apply(p.residuals, residuals, 1);
    if (jacobian != nullptr) scales_.apply(p.jacobian, jacobian, n_);
    return true;
  }

  CountedResiduals& residuals_;
  const GroupScales& scales_;
  InterruptionLatch& latch_;
  std::size_t n_;
};

// Ends a generation at every LM iteration (iteration 0 of a solve is its starting point, not an
// iteration), and stops Ceres once the run was interrupted.
class IterationEnd final : public ceres::IterationCallback {
 public:
  IterationEnd(Context& context, InterruptionLatch& latch) : context_(context), latch_(latch) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (latch_.interrupted()) return ceres::SOLVER_ABORT;
    if (summary.iteration > 0 && !latch_.guard([&] { context_.end_generation(); }))
      return ceres::SOLVER_ABORT;
    return ceres::SOLVER_CONTINUE;
  }

 private:
  Context& context_;
  InterruptionLatch& latch_;
};

class CeresRun {
 public:
  CeresRun(Context& context, const CeresOptions& options, CeresDerivatives derivatives)
      : context_(context),
        options_(options),
        irls_(options.irls && !context.problem().residual_groups.empty()),
        residuals_(context, derivatives, options.numeric_relative_step,
                   options.differences == "forward"),
        scales_(context.problem().residual_groups, context.problem().residual_count),
        block_(residuals_, scales_, latch_, context.dimension(), context.problem().residual_count),
        iteration_end_(context, latch_),
        x_(options.start == "random" ? random_point() : context.start()),
        problem_(problem_options()) {
    problem_.AddResidualBlock(&block_, nullptr, x_.data());
    for (std::size_t j = 0; j < x_.size(); ++j) {
      problem_.SetParameterLowerBound(x_.data(), static_cast<int>(j), context.lower()[j]);
      problem_.SetParameterUpperBound(x_.data(), static_cast<int>(j), context.upper()[j]);
    }
    solver_.minimizer_type = ceres::TRUST_REGION;
    solver_.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    solver_.linear_solver_type = ceres::DENSE_QR;
    solver_.num_threads = 1;
    solver_.logging_type = ceres::SILENT;
    solver_.minimizer_progress_to_stdout = false;
    solver_.max_num_line_search_step_size_iterations = 0;  // no projected line search
    solver_.function_tolerance = options.function_tolerance;
    solver_.gradient_tolerance = options.gradient_tolerance;
    solver_.parameter_tolerance = options.parameter_tolerance;
    solver_.min_trust_region_radius = kMinTrustRegionRadius;
    solver_.max_trust_region_radius = kMaxTrustRegionRadius;
    solver_.callbacks.push_back(&iteration_end_);
  }

  std::size_t replaced_jacobians() const { return residuals_.replaced_jacobians(); }

  Outcome run() {
    while (true) {
      const std::size_t before = context_.evaluations();
      // Ceres' first request is the Jacobian at the start; ask for the residuals first (the
      // Jacobian directly with exact derivatives), so that a start where they are undefined is
      // replaced instead of failing Ceres.
      const bool valid =
          (residuals_.exact() ? residuals_.with_jacobian(x_) : residuals_.residuals(x_)).valid;
      if (valid) {
        if (context_.remaining() < residuals_.jacobian_cost(x_)) throw BudgetExhausted{};
        if (std::optional<Outcome> end = descend()) return *end;
      }
      if (context_.evaluations() == before)
        return {Termination::kFailed, "ceres: a start made no evaluation"};
      // A new start only if its first Jacobian fits in the budget.
      if (context_.remaining() < residuals_.new_point_jacobian_cost()) throw BudgetExhausted{};
      const std::vector<double> next = random_point();
      std::copy(next.begin(), next.end(), x_.begin());  // x_'s storage is Ceres' parameter block
      context_.add_restart();
    }
  }

 private:
  static ceres::Problem::Options problem_options() {
    ceres::Problem::Options options;
    options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    return options;
  }

  std::vector<double> random_point() {
    std::vector<double> x(context_.dimension());
    sample_uniform(context_, x);
    return x;
  }

  // LM from x_ until Ceres stops by itself or max_iterations iterations: nothing when the run
  // goes on with a restart, else how it ends.
  std::optional<Outcome> descend() {
    std::size_t iterations = 0;
    double radius = options_.initial_trust_region_radius;
    while (true) {
      if (irls_) scales_.reweight(residuals_.residuals(x_).residuals);
      solver_.initial_trust_region_radius = radius;
      solver_.max_num_iterations =
          irls_ ? 1 : static_cast<int>(options_.max_iterations);  // checked by validate()
      const std::size_t before = context_.evaluations();
      ceres::Solver::Summary summary;
      ceres::Solve(solver_, &problem_, &summary);
      latch_.rethrow_if_interrupted();
      const std::size_t done = summary.iterations.empty() ? 0 : summary.iterations.size() - 1;
      iterations += done;
      switch (summary.termination_type) {
        case ceres::CONVERGENCE:
          return stop(summary.message);
        case ceres::NO_CONVERGENCE:
          if (!irls_ || iterations >= options_.max_iterations) return stop(summary.message);
          if (done == 0 && context_.evaluations() == before)
            return Outcome{Termination::kFailed, "ceres: a solve made no progress"};
          radius = std::clamp(summary.iterations.back().trust_region_radius, kMinTrustRegionRadius,
                              kMaxTrustRegionRadius);
          break;
        case ceres::FAILURE:
          return Outcome{Termination::kFailed, "ceres: " + summary.message};
        default:  // USER_SUCCESS, USER_ABORT: only our callback could have said so
          return Outcome{Termination::kFailed, "ceres: unexpected stop: " + summary.message};
      }
    }
  }

  std::optional<Outcome> stop(const std::string& message) const {
    if (options_.restarts) return std::nullopt;
    return Outcome{Termination::kConverged, "ceres: " + message};
  }

  Context& context_;
  const CeresOptions& options_;
  const bool irls_;
  InterruptionLatch latch_;
  CountedResiduals residuals_;
  GroupScales scales_;
  ResidualBlock block_;
  IterationEnd iteration_end_;
  std::vector<double> x_;  // the parameter block Ceres works on: never reallocated
  ceres::Problem problem_;
  ceres::Solver::Options solver_;
};

}  // namespace

Outcome run_ceres(Context& context, const CeresOptions& options, CeresDerivatives derivatives) {
  CeresRun run(context, options, derivatives);
  // The interruptions end the run as usual, with a word on replaced Jacobians where there were.
  auto with_note = [&](Outcome outcome) {
    if (const std::size_t replaced = run.replaced_jacobians(); replaced > 0)
      outcome.message += (outcome.message.empty() ? "" : "; ") + std::to_string(replaced) +
                         " exact Jacobians were not finite and were taken by differences";
    return outcome;
  };
  try {
    return with_note(run.run());
  } catch (const BudgetExhausted&) {
    if (run.replaced_jacobians() == 0) throw;
    return with_note({Termination::kBudgetExhausted, ""});
  } catch (const StopRequested&) {
    if (run.replaced_jacobians() == 0) throw;
    return with_note({Termination::kStoppedByObserver, ""});
  }
}

const CeresBackend* quadtune_ceres_backend() {
  static const CeresBackend backend{&run_ceres};
  return &backend;
}

}  // namespace quadtune
