#pragma once

// `ceres` and `ceres-autodiff`: Levenberg-Marquardt on the problem's residuals with the trust
// region minimizer of Ceres Solver (S. Agarwal, K. Mierle and the Ceres Solver team, "Ceres
// Solver", http://ceres-solver.org; K. Levenberg, Quart. Appl. Math. 2:164-168, 1944;
// D. W. Marquardt, J. SIAM 11(2):431-441, 1963). Built only with Ceres (QUADTUNE_WITH_CERES).
//
//   ceres           Jacobians by differences of the residuals, written here rather than taken
//                   from ceres::NumericDiffCostFunction so that every evaluation is counted and
//                   the stencil stays inside the box. Step h_j = numeric_relative_step *
//                   max(1, |x_j|) (at most a quarter of the box). `differences`:
//                   forward (the default): (r(x + h) - r(x)) / h, h pointing into the box, n
//                   evaluations per Jacobian; a stencil point whose residuals are undefined (a
//                   diverged simulation) gives a zero column.
//                   central: (r(x + h) - r(x - h)) / 2h, 2n evaluations; within h of a bound the
//                   one-sided second-order formula (-3 r(x) + 4 r(x + h) - r(x + 2h)) / 2h, h
//                   pointing into the box, still 2 evaluations. A stencil point whose residuals
//                   are undefined falls back to a one-sided first-order difference, or a zero
//                   column when both sides diverge.
//                   Either way one more evaluation at the point unless it was just evaluated (it
//                   always was at an accepted step, so an LM iteration costs n + 1 or 2n + 1).
//                   The stencil's n or 2n points are evaluated as one batch of the problem's
//                   batch residuals (Problem::batch_residuals: the quadrotor's SIMD lanes, and in
//                   a campaign the shared lanes), each trial point as a batch of one; they are
//                   counted and recorded point by point in the order of the columns, so the run
//                   is the one the residuals taken one at a time give, bit for bit.
//   ceres-autodiff  The problem's exact residual Jacobian (Problem::residual_jacobian, e.g.
//                   forward-mode Jets): one evaluation and one gradient evaluation each. Where
//                   it has non-finite entries (a guard: the quadrotor's no longer do), that
//                   Jacobian is taken by central differences instead, 2n more evaluations.
//
// Both evaluate a trial point's residuals alone (one evaluation), and the Jacobian only where
// Ceres accepts the step. Residuals that are undefined or not finite make a failed evaluation
// for Ceres (it never sees a non-finite value). The context records the true objective at every
// point either way, so the best point, the history and the budget are those of f, not of the
// least-squares cost.
//
// The surrogate. Without residual groups, f = sum r_i^2 and Ceres minimizes f itself (up to its
// factor 1/2). With groups (the quadrotor: f = J = sum_g ||r_g||, ||r_g|| = J_g), the plain sum
// of squares sum_g J_g^2 is only a surrogate, with other minimizers. Option `irls` (iteratively
// reweighted least squares; P. J. Green, J. R. Stat. Soc. B 46(2):149-192, 1984) scales group g's
// residuals and Jacobian rows by 1/sqrt(2 ||r_g(x_k)||) at the current point x_k, i.e. weight
// 1/(2 J_g) on J_g^2: the weighted cost's gradient at x_k is then half of grad f, and since
// J_g(y) <= (J_g(y)^2 / J_g(x_k) + J_g(x_k)) / 2, any decrease of the weighted cost from x_k
// decreases f (majorize-minimize). The weights are fixed within a Ceres solve (Ceres' step
// acceptance compares costs), so with irls each Ceres solve is one LM iteration, and the weights
// are recomputed at the point it ends on (the cached residuals: no extra evaluation); the trust
// region radius carries over from one solve to the next. irls has no effect without groups.
// It is the default: on `step` (budget 2000, seed 1, start=centre and for `ceres` central
// differences) it ends lower for both, `ceres` J = 0.729 against 0.769 and `ceres-autodiff` 0.0477
// against 0.0525 (docs/optimizers.md).
//
// Bounds: SetParameterLowerBound/UpperBound; Ceres projects each trust-region step onto the box.
// Its projected line search for bounded problems is turned off (a search iteration limit of 0),
// so every trial point is exactly the projected step. Every evaluated point lies in the box.
//
// Starts: `start` = random (the default: uniform in the box, from the run's generator, so each
// seed starts elsewhere) or centre (Context::start(): the problem's start, or the box centre). A
// start whose residuals are undefined is replaced by a random point (counted as a restart, whatever
// `restarts` says): Ceres needs a Jacobian there. With restarts=random, each time Ceres stops by
// itself (CONVERGENCE, or max_iterations LM iterations from that start) the run restarts from a
// uniform random point, until the budget is spent; with none, the run ends there as converged, with
// Ceres' message. Ceres' FAILURE ends the run as failed with Ceres' message (the best point is
// kept).
//
// Budget: the context refuses every evaluation past the budget. The callbacks Ceres calls never
// let that (or an observer's stop) unwind through Ceres: they latch it and tell Ceres to stop
// (a failed evaluation, then SOLVER_ABORT), and the run rethrows it once Ceres has returned.
// `ceres` never spends evaluations on a Jacobian it cannot finish: a new start needs s + 1 left
// (s = n forward, 2n central), and once a trial point leaves fewer than s (what its Jacobian
// would cost if Ceres accepted it), the run ends as budget exhausted. So it may leave up to s
// evaluations unspent.
// `ceres-autodiff` spends its whole budget (unless a non-finite Jacobian's differences do not
// fit). A Jacobian interrupted by an observer's stop is answered with the point's residuals and
// zeros, so that Ceres goes on to its iteration callback (a failed Jacobian is fatal to Ceres, and
// logged). A diverged trial point counts as an evaluation and is a failed step to Ceres, which
// shrinks its trust region; it never aborts the run.

#include <cstddef>
#include <span>
#include <string>

#include "quadtune/optimizers/backends.h"
#include "quadtune/optimizers/choices.h"
#include "quadtune/optimizers/optimizer.h"

namespace quadtune {

// How `ceres` takes its Jacobians.
enum class Differences { kForward, kCentral };
inline constexpr OptionName<Differences> kDifferencesNames[] = {{Differences::kForward, "forward"},
                                                                {Differences::kCentral, "central"}};
constexpr std::span<const OptionName<Differences>> option_names(Differences) {
  return kDifferencesNames;
}

enum class CeresDerivatives {
  kDifferences,  // `ceres`: differences of the residuals, forward or central
  kExact,        // `ceres-autodiff`: the problem's residual Jacobian
};

struct CeresOptions {
  bool irls = true;
  Restarts restarts = Restarts::kRandom;
  bool compress = true;
  // The defaults by measurement on `step` (docs/optimizers.md): a random start per seed, forward
  // differences.
  Start start = Start::kRandom;
  Differences differences = Differences::kForward;  // `ceres` only
  std::size_t max_iterations = 100;                 // LM iterations per start
  // Ceres' own defaults (Solver::Options).
  double function_tolerance = 1e-6;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  double numeric_relative_step = 1e-6;  // `ceres` only
  double initial_trust_region_radius = 1e4;

  // `numeric` lists numeric_relative_step, which only `ceres` uses.
  template <class Visitor>
  void visit(Visitor& v, bool numeric) {
    v("irls", irls,
      "reweight each residual group by 1/sqrt(2 ||r_g||) so that LM descends f = sum ||r_g||, not "
      "sum ||r_g||^2 (no effect without groups)");
    v("restarts", restarts,
      "none, or random: restart from a random point whenever Ceres stops before the budget");
    v("compress", compress,
      "give Ceres each Jacobian's normal equations (n + 1 rows) instead of the m residuals: the "
      "same steps up to rounding, at a cost that does not grow with m");
    v("start", start, "centre (the problem's start, or the box centre) or random");
    v("max_iterations", max_iterations, "LM iterations per start");
    v("function_tolerance", function_tolerance, "Ceres: stop when |cost change| / cost is below");
    v("gradient_tolerance", gradient_tolerance, "Ceres: stop when the projected gradient is below");
    v("parameter_tolerance", parameter_tolerance, "Ceres: stop when |step| / |x| is below");
    if (numeric) {
      v("differences", differences,
        "Jacobians by forward (n + 1 evaluations) or central (2n + 1) differences");
      v("numeric_relative_step", numeric_relative_step,
        "difference step relative to max(1, |x_j|)");
    }
    v("initial_trust_region_radius", initial_trust_region_radius, "Ceres: the first trust region");
  }
  std::string validate() const;
};

// The Options type of each optimizer: the same fields, listed without numeric_relative_step for
// exact derivatives.
template <CeresDerivatives D>
struct CeresOptionsFor : CeresOptions {
  template <class Visitor>
  void visit(Visitor& v) {
    CeresOptions::visit(v, D == CeresDerivatives::kDifferences);
  }
};

// "" when `problem` has what `derivatives` needs (residuals; and for kExact their Jacobian).
std::string check_ceres(const Problem& problem, CeresDerivatives derivatives);
// The run itself, directly (ceres_optimizer.cpp, the only unit that calls Ceres): the library's
// backend (optimizers/backends.h).
Outcome run_ceres(Context& context, const CeresOptions& options, CeresDerivatives derivatives);

template <CeresDerivatives D>
class CeresLevenbergMarquardt {
 public:
  static constexpr bool kNumeric = D == CeresDerivatives::kDifferences;
  static constexpr const char* kName = kNumeric ? "ceres" : "ceres-autodiff";
  static constexpr const char* kDescription =
      kNumeric ? "Levenberg-Marquardt on the residuals, difference Jacobians, restarts (Ceres)"
               : "Levenberg-Marquardt on the residuals, exact residual Jacobian, restarts (Ceres)";
  using Options = CeresOptionsFor<D>;

  // `run`: the backend that runs it (optimizers/backends.h).
  explicit CeresLevenbergMarquardt(const Options& options, CeresFunction run = &run_ceres)
      : options_(options), run_(run) {}
  const Options& options() const { return options_; }
  Outcome run(Context& context) const { return run_(context, options_, D); }
  std::string check(const Problem& problem) const { return check_ceres(problem, D); }

 private:
  Options options_;
  CeresFunction run_;
};

using CeresNumeric = CeresLevenbergMarquardt<CeresDerivatives::kDifferences>;
using CeresAutodiff = CeresLevenbergMarquardt<CeresDerivatives::kExact>;

}  // namespace quadtune
