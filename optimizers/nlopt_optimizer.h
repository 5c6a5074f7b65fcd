#pragma once

// `nlopt:<ALGORITHM>`: any algorithm of NLopt (S. G. Johnson, "The NLopt nonlinear-optimization
// package", https://github.com/stevengj/nlopt), by its NLopt name, as a baseline. Built only with
// QUADTUNE_WITH_NLOPT (NLopt 2.7). For example:
//
//   local, derivative-free
//     LN_BOBYQA        M. J. D. Powell, "The BOBYQA algorithm for bound constrained optimization
//                      without derivatives", Cambridge NA Report NA2009/06, 2009
//     LN_COBYLA        M. J. D. Powell, "A direct search optimization method that models the
//                      objective and constraint functions by linear interpolation", Advances in
//                      Optimization and Numerical Analysis, 51-67, 1994
//     LN_NEWUOA_BOUND  M. J. D. Powell, "The NEWUOA software for unconstrained optimization
//                      without derivatives", Large-Scale Nonlinear Optimization, 255-297, 2006,
//                      with Johnson's bound-constrained modification
//     LN_NELDERMEAD    J. A. Nelder and R. Mead, "A simplex method for function minimization",
//                      The Computer Journal 7(4):308-313, 1965 (bounds after M. J. Box, 1965)
//     LN_SBPLX         Johnson's re-implementation of T. Rowan's Subplex, "Functional stability
//                      analysis of numerical algorithms", PhD thesis, U. Texas at Austin, 1990
//     LN_PRAXIS        R. P. Brent, "Algorithms for Minimization without Derivatives",
//                      Prentice-Hall, 1972 (principal axis)
//   global, derivative-free
//     GN_CRS2_LM       P. Kaelo and M. M. Ali, "Some variants of the controlled random search
//                      algorithm for global optimization", J. Optim. Theory Appl. 130(2):253-264,
//                      2006 (after W. L. Price, 1983)
//     GN_ISRES         T. P. Runarsson and X. Yao, "Search biases in constrained evolutionary
//                      optimization", IEEE Trans. SMC C 35(2):233-243, 2005
//     GN_ESCH          C. H. da Silva Santos, M. S. Goncalves and H. E. Hernandez-Figueroa,
//                      "Designing novel photonic devices by bio-inspired computing", IEEE
//                      Photonics Technology Letters 22(15):1177-1179, 2010
//     GN_DIRECT_L      J. M. Gablonsky and C. T. Kelley, "A locally-biased form of the DIRECT
//                      algorithm", J. Global Optim. 21(1):27-37, 2001 (after D. R. Jones,
//                      C. D. Perttunen and B. E. Stuckman, 1993)
//     G_MLSL+LOCAL, G_MLSL_LDS+LOCAL
//                      multi-level single linkage, A. H. G. Rinnooy Kan and G. T. Timmer,
//                      "Stochastic global optimization methods", Math. Programming 39:27-78,
//                      1987; _LDS draws a Sobol sequence (S. Kucherenko and Y. Sytsko,
//                      Comput. Optim. Appl. 30:297-318, 2005). LOCAL is the local optimizer,
//                      e.g. nlopt:G_MLSL_LDS+LN_BOBYQA.
//   gradient-based (LD_*, GD_*; e.g. LD_LBFGS, D. C. Liu and J. Nocedal, Math. Programming
//                      45:503-528, 1989, in L. Luksan's implementation)
//                      need Problem::gradient: check() refuses a problem without one, listing
//                      the derivative-free names. Each call with a gradient goes through
//                      Context::evaluate_gradient and counts one evaluation and one gradient
//                      evaluation; a gradient that is not finite ends the run as failed, saying
//                      at which evaluation (NLopt would otherwise step to NaN).
//
// An unknown name throws std::invalid_argument listing the valid ones. AUGLAG, AUGLAG_EQ, G_MLSL
// and G_MLSL_LDS need "+LOCAL"; GN_/GD_MLSL(_LDS) and the LN_/LD_AUGLAG variants accept one.
// Not offered: LN_NEWUOA (it ignores bounds; LN_NEWUOA_BOUND does not), LD_LBFGS_NOCEDAL (not
// implemented in NLopt), and GD_STOGO, GD_STOGO_RAND and GN_AGS, which are only in NLopt's C++
// library, libnlopt_cxx, while NLopt::nlopt is the C one.
//
// Bounds: the problem's box is given to NLopt as its own bound constraints, which every algorithm
// above respects (PRAXIS, which is unconstrained, sees +infinity outside the box, where NLopt
// does not call the objective). Every start is inside the box.
//
// Start: `centre` is Context::start(), the problem's suggested start or else the centre of the
// box; `random` (the default) a uniform point drawn from the run's generator. The test functions'
// optima (sphere, rastrigin, ackley) lie at the box centre, so `centre` finds them at the first
// evaluation, and a local method started there is the same run for every seed; `random` makes the
// run depend on its seed, as the benchmark's comparisons assume.
//
// Budget: NLopt's maxeval is set to what remains of the budget, and every objective call goes
// through the Context inside an InterruptionLatch. When the Context refuses (budget spent) or an
// observer stops the run, the callback throws nlopt::forced_stop, which nlopt.hpp's wrapper turns
// into NLopt's graceful stop; once NLopt has returned, the latch rethrows the interruption, so
// minimize() reports budget_exhausted or stopped_by_observer as for every optimizer. An
// exception from the problem itself is carried across NLopt the same way and rethrown.
//
// Results: MAXEVAL_REACHED with the budget spent is budget_exhausted, never success. SUCCESS,
// STOPVAL, FTOL and XTOL_REACHED mean the algorithm converged: with `restarts` (the default) it
// starts again from a new seeded random point, counting a restart (Summary::restarts), until the
// budget is spent, so local and global methods spend the same budget; without, the run ends
// converged. MAXEVAL_REACHED while budget remains (PRAXIS counts the points outside the box that
// NLopt answers without evaluating) continues from NLopt's best point, without counting a
// restart. MAXTIME_REACHED (no time limit is set) is stopped_by_observer. ROUNDOFF_LIMITED ends
// the run as failed without restarts; with them it counts as converging and restarts, since a
// local method that converges to an optimum at x = 0 or f = 0 (sphere, Rastrigin), where no
// relative tolerance can hold, typically ends so (BOBYQA and NEWUOA do, after reaching
// f ~ 1e-40), and ending the whole run there would leave its budget unspent. An NLopt failure,
// invalid arguments and out of memory end the run as failed, with NLopt's message; an NLopt run
// that returns without evaluating anything also fails, so no loop can spin. In every case the
// best point seen is the Context's, not NLopt's.
//
// Tolerances: xtol_rel and ftol_rel are the stopping tolerances of the local methods (LN_*,
// LD_*, AUGLAG) and of MLSL's local optimizer; the global methods get none and run until their
// evaluation limit. The defaults, 1e-10 and 1e-12, are tight, so that a local run ends only at an
// optimum and the restarts, not early stops, spend the budget. (NLopt's MLSL would otherwise
// impose xtol_rel = 1e-7, ftol_rel = 1e-15 on a local optimizer that has none.) `population` is
// used by CRS2, ISRES, ESCH and MLSL and ignored by the others (CRS2 needs at least dimension + 1:
// check() says so).
//
// Initial step: `initial_step` sets the local methods' initial step to a fraction of each box
// width (at most half: BOBYQA needs 2 steps to fit in the box). The default, 0, keeps NLopt's:
// a quarter of the width, but 0.75 of the distance to a bound where x0 is nearer, so that a
// random start near a bound gets a tiny step in that coordinate. COBYLA, which scales the
// variables by the step, suffers from it (median best on sphere:10 at 1,000 evaluations, seeds
// 1-5: 0.015 with NLopt's step, 2.6e-20 with initial_step=0.25). But with initial_step=0.25,
// NEWUOA_BOUND can stall inside NLopt (its MMA trust-region subproblem ran for minutes without
// evaluating, on sphere:5 after 543 evaluations), where no budget or observer can stop it, since
// NLopt makes no call back. So the default stays NLopt's.
//
// Seeds: NLopt's random generator (used by CRS2, ISRES, ESCH, MLSL, PRAXIS, DIRECT_L_RAND, ...)
// is NLopt's own, not the run's, so before every NLopt run, restarts included, nlopt::srand() is
// called with a seed drawn from the run's own generator: the same quadtune seed gives the same
// run. That generator is one per process, or one per thread where NLopt was compiled with
// thread-local storage (its mt19937ar.c does so for GCC, MSVC and Intel; Debian's 2.7.1 is such a
// build). The first NLopt run of a process tests which it is, with a short CRS2 run that another
// thread reseeds under: with a thread-local generator NLopt runs on several threads run freely;
// otherwise, so that a seed means the same run on any build, every NLopt run (seeding plus the
// whole optimization, its objective evaluations included) holds one process-wide mutex, taken
// per NLopt run. Under that mutex an objective or observer that starts an nlopt run from inside
// one would deadlock.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "quadtune/optimizers/choices.h"
#include "quadtune/optimizers/optimizer.h"
#include "quadtune/optimizers/problem.h"

namespace quadtune {

struct NloptOptions {
  Start start = Start::kRandom;
  double initial_step = 0.0;  // fraction of each box width; 0: NLopt's default
  Restarts restarts = Restarts::kRandom;
  double xtol_rel = 1e-10;     // local methods only; 0 disables
  double ftol_rel = 1e-12;     // local methods only; 0 disables
  std::size_t population = 0;  // 0: NLopt's default

  template <class Visitor>
  void visit(Visitor& v) {
    v("start", start,
      "centre (the problem's start, else the box centre) or random (seeded uniform point)");
    v("initial_step", initial_step,
      "initial step as a fraction of each box width, in (0, 0.5]; 0: NLopt's default (a "
      "quarter of the width, less near a bound)");
    v("restarts", restarts,
      "none, or random: restart from a new random point after converging, until the budget");
    v("xtol_rel", xtol_rel, "relative x tolerance of local methods and MLSL's local optimizer");
    v("ftol_rel", ftol_rel, "relative f tolerance of local methods and MLSL's local optimizer");
    v("population", population,
      "population (CRS2, ISRES, ESCH) or points per iteration (MLSL); 0: NLopt's default");
  }
  std::string validate() const;
};

class NloptOptimizer {
 public:
  static constexpr const char* kPrefix = "nlopt:";
  static constexpr const char* kName = "nlopt:<ALGORITHM>";
  static constexpr const char* kDescription =
      "any NLopt algorithm by name, e.g. LN_BOBYQA, LN_SBPLX, GN_CRS2_LM, G_MLSL_LDS+LN_BOBYQA "
      "(Johnson, NLopt)";
  using Options = NloptOptions;

  // `algorithm` is an NLopt name such as "LN_BOBYQA" or "G_MLSL_LDS+LN_BOBYQA"; throws
  // std::invalid_argument listing the valid names.
  NloptOptimizer(std::string_view algorithm, const Options& options);

  const Options& options() const { return options_; }
  const std::string& algorithm() const { return algorithm_; }
  std::string name() const { return kPrefix + algorithm_; }
  bool needs_gradient() const { return needs_gradient_; }
  std::string check(const Problem& problem) const;
  Outcome run(Context& context) const;

  // Every name the constructor accepts, as listed in its error ("G_MLSL+<LOCAL>", ...), and the
  // derivative-free ones.
  static std::vector<std::string> algorithm_names();
  static std::vector<std::string> derivative_free_names();

 private:
  Options options_;
  std::string algorithm_;
  int main_ = 0;    // nlopt_algorithm
  int local_ = -1;  // nlopt_algorithm of the local optimizer, or -1
  bool needs_gradient_ = false;
};

}  // namespace quadtune
