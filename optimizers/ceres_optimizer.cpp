#include "quadtune/optimizers/ceres_optimizer.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "quadtune/optimizers/difference_jacobian.h"
#include "quadtune/optimizers/population.h"
#include "quadtune/optimizers/residual_normal_equations.h"

namespace quadtune {

namespace {

// The bounds Ceres puts on its trust region radius (Solver::Options).
constexpr double kMinTrustRegionRadius = 1e-32;
constexpr double kMaxTrustRegionRadius = 1e16;

// Where each residual group ends: the problem's groups, or one group of all residuals.
std::vector<std::size_t> group_ends(const std::vector<std::size_t>& groups,
                                    std::size_t residual_count) {
  if (groups.empty()) return {residual_count};
  std::vector<std::size_t> ends;
  std::size_t end = 0;
  for (std::size_t size : groups) ends.push_back(end += size);
  return ends;
}

// One point's residuals as the problem gives them (unweighted), with their Jacobian where it was
// computed (row-major, residuals x dimension), and with compression each group's sum of squares.
struct PointResiduals {
  std::vector<double> x;
  std::vector<double> residuals;
  std::vector<double> jacobian;
  std::vector<double> squares;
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
// The methods throw RunInterrupted like the context; the callbacks catch it. With compression,
// the last Jacobian is kept as its groups' normal equations
// (optimizers/residual_normal_equations.h), and every point's groups' sums of squares.
class CountedResiduals {
 public:
  CountedResiduals(Context& context, CeresDerivatives derivatives, double relative_step,
                   bool forward, bool compress)
      : context_(context),
        derivatives_(derivatives),
        forward_(forward && derivatives == CeresDerivatives::kDifferences),
        n_(context.dimension()),
        m_(context.problem().residual_count),
        differences_(context.lower(), context.upper(), relative_step, forward_, m_) {
    for (PointResiduals* p : {&last_, &last_jacobian_}) {
      p->x.resize(n_);
      p->residuals.resize(m_);
    }
    last_jacobian_.jacobian.resize(m_ * n_);
    if (speculation_possible()) speculative_.resize(m_ * n_);
    if (compress) normal_.emplace(group_ends(context.problem().residual_groups, m_), n_);
  }

  // The normal equations of the last Jacobian; with compression only.
  const ResidualNormalEquations& normal() const { return *normal_; }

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

  // The residuals at x: one counted evaluation unless x was the last point seen. Evaluated as
  // a batch (Problem::batch_residuals: the lanes, or a campaign's shared lanes): where the
  // problem's lanes are free (Problem::lanes), with the first points of x's forward stencil,
  // which the Jacobian at x needs if Ceres accepts x. Those are counted when it does
  // (with_jacobian), so the record is the one evaluating them then would give.
  const PointResiduals& residuals(std::span<const double> x) {
    if (const PointResiduals* p = known(x)) return *p;
    last_.set = false;
    speculated_ = 0;
    std::copy(x.begin(), x.end(), last_.x.begin());
    const ResidualTarget target{last_.residuals.data(), 1};
    ResidualOutcome outcome;
    const std::size_t ahead = speculation();
    if (ahead == 0) {
      context_.evaluate_residuals(PointSet{last_.x, n_}, {&target, 1}, {&outcome, 1});
    } else {
      const std::vector<double>& stencil = differences_.stencil(last_.x, speculative_.data());
      points_.assign(last_.x.begin(), last_.x.end());
      points_.insert(points_.end(), stencil.begin(), stencil.begin() + ahead * n_);
      targets_.assign(1, target);
      targets_.insert(targets_.end(), differences_.targets().begin(),
                      differences_.targets().begin() + ahead);
      outcomes_.assign(1 + ahead, ResidualOutcome{});
      evaluate_residual_batch(context_.problem(), PointSet{points_, n_}, targets_, outcomes_);
      outcome = outcomes_[0];
      context_.record_residuals(PointSet{last_.x, n_}, {&outcome, 1});
      speculated_ = ahead;
    }
    last_.valid = outcome.valid && all_finite_values(last_.residuals);
    if (normal_ && last_.valid) {
      last_.squares.resize(normal_->groups());
      normal_->squares(last_.residuals, last_.squares);
    }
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
                  all_finite_values(out.residuals);
      // A Jacobian with non-finite entries (say a Jet through sqrt at 0) is replaced by
      // differences, if the budget can pay for them.
      if (out.valid && !all_finite_values(out.jacobian)) {
        if (context_.remaining() < stencil_cost()) throw BudgetExhausted{};
        differences = true;
        ++replaced_jacobians_;
      }
    } else {
      const PointResiduals& base = residuals(x);
      out.valid = base.valid;
      std::copy(base.residuals.begin(), base.residuals.end(), out.residuals.begin());
    }
    if (out.valid && differences) out.valid = difference_jacobian(out);
    speculated_ = 0;
    if (out.valid && normal_) {
      normal_->set(out.residuals, out.jacobian);
      out.squares.assign(normal_->squares().begin(), normal_->squares().end());
    }
    out.has_jacobian = out.valid;
    out.set = true;
    return out;
  }

 private:
  // How many stencil points to evaluate with a new point: the problem's free lanes, if the
  // budget can pay for the point and its Jacobian (forward differences only).
  std::size_t speculation() const {
    if (!speculation_possible() || context_.remaining() < 1 + stencil_cost()) return 0;
    return std::min(context_.problem().lanes - 1, n_);
  }
  bool speculation_possible() const { return !exact() && forward_ && context_.problem().lanes > 1; }

  // out.jacobian by differences at out.x, the stencil's points counted (and, but for those
  // evaluated ahead with out.x, evaluated) as one batch. True if every value is finite.
  bool difference_jacobian(PointResiduals& out) {
    std::size_t done = 0;  // stencil points evaluated ahead
    if (speculated_ > 0 && last_.at(out.x)) {
      std::swap(out.jacobian, speculative_);  // holds their residuals; out's old one is free
      done = speculated_;
    }
    const std::vector<double>& stencil = differences_.stencil(out.x, out.jacobian.data());
    const std::size_t size = differences_.size();
    outcomes_.resize(std::max(outcomes_.size(), 1 + size));
    const std::span<ResidualOutcome> outcomes = std::span<ResidualOutcome>(outcomes_).subspan(1);
    if (done > 0)
      context_.record_residuals(PointSet{std::span<const double>(stencil).first(done * n_), n_},
                                outcomes.first(done));
    context_.evaluate_residuals(PointSet{std::span<const double>(stencil).subspan(done * n_), n_},
                                differences_.targets().subspan(done),
                                outcomes.subspan(done, size - done));
    return differences_.finish(out.residuals, outcomes.first(size), out.jacobian);
  }

  Context& context_;
  CeresDerivatives derivatives_;
  bool forward_;  // forward differences (else central)
  std::size_t n_, m_;
  std::size_t replaced_jacobians_ = 0;
  PointResiduals last_, last_jacobian_;
  DifferenceJacobian differences_;
  // A batch's points, targets and outcomes (a new point and its stencil's first points; or a
  // stencil, outcomes_[1...]).
  std::vector<double> points_;
  std::vector<ResidualTarget> targets_;
  std::vector<ResidualOutcome> outcomes_;
  // The residuals of stencil points evaluated ahead with last_ (the first speculated_ columns;
  // residuals x dimension), and their outcomes in outcomes_[1...].
  std::vector<double> speculative_;
  std::size_t speculated_ = 0;
  std::optional<ResidualNormalEquations> normal_;  // with compression
};

// The scale of each residual group: 1, or with IRLS 1/sqrt(2 ||r_g||) at the weighting point.
class GroupScales {
 public:
  GroupScales(const std::vector<std::size_t>& groups, std::size_t residual_count)
      : ends_(group_ends(groups, residual_count)), scales_(ends_.size(), 1.0) {}

  std::span<const double> scales() const { return scales_; }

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
// where the residuals are undefined. With compression the block has n + 1 residuals: at a point
// with a Jacobian the compressed rows of its normal equations, elsewhere (a trial point, whose
// residuals Ceres only takes the cost of) n zeros and the norm of the scaled residuals.
//
// Interruptions never reach Ceres as a failed Jacobian (which Ceres treats as fatal, and logs):
// after a trial point's residuals, the run stops as budget exhausted if the remaining budget could
// not pay for the Jacobian there, so Ceres never asks for one it cannot have; and a Jacobian
// interrupted by an observer's stop is answered with the point's known residuals and a zero
// Jacobian. Either way Ceres then runs the iteration callback, which aborts.
class ResidualBlock final : public ceres::CostFunction {
 public:
  ResidualBlock(CountedResiduals& residuals, const GroupScales& scales, InterruptionLatch& latch,
                std::size_t n, std::size_t m, bool compressed)
      : residuals_(residuals), scales_(scales), latch_(latch), n_(n), compressed_(compressed) {
    set_num_residuals(static_cast<int>(compressed ? n + 1 : m));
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
    if (!compressed_) {
      scales_.apply(p.residuals, residuals, 1);
      if (jacobian != nullptr) scales_.apply(p.jacobian, jacobian, n_);
    } else if (jacobian == nullptr) {
      std::fill(residuals, residuals + n_, 0.0);
      residuals[n_] = scaled_residual_norm(scales_.scales(), p.squares);
    } else {
      residuals_.normal().compressed(scales_.scales(), {residuals, n_ + 1},
                                     {jacobian, (n_ + 1) * n_});
    }
    return true;
  }

  CountedResiduals& residuals_;
  const GroupScales& scales_;
  InterruptionLatch& latch_;
  std::size_t n_;
  bool compressed_;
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
        compressed_(options.compress && context.problem().residual_count > context.dimension() + 1),
        residuals_(context, derivatives, options.numeric_relative_step,
                   options.differences == Differences::kForward, compressed_),
        scales_(context.problem().residual_groups, context.problem().residual_count),
        block_(residuals_, scales_, latch_, context.dimension(), context.problem().residual_count,
               compressed_),
        iteration_end_(context, latch_),
        x_(options.start == Start::kRandom ? random_point() : context.start()),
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
    if (options_.restarts == Restarts::kRandom) return std::nullopt;
    return Outcome{Termination::kConverged, "ceres: " + message};
  }

  Context& context_;
  const CeresOptions& options_;
  const bool irls_;
  InterruptionLatch latch_;
  const bool compressed_;  // Ceres sees the normal equations' n + 1 rows, not the m residuals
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

}  // namespace quadtune
