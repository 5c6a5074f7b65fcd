#pragma once

// `pagmo:<algorithm>`: the single-objective, box-bounded algorithms of pagmo2 (F. Biscani and
// D. Izzo, "A parallel global multiobjective framework for optimization: pagmo", Journal of Open
// Source Software 5(53):2338, 2020), Debian's libpagmo-dev 2.18, by name, under quadtune's budget.
// Built only with QUADTUNE_WITH_PAGMO. Members and their sources:
//
//   cmaes                N. Hansen, "The CMA evolution strategy: a comparing review", 2006
//   xnes                 T. Glasmachers et al., "Exponential natural evolution strategies",
//                        GECCO 2010
//   de                   R. Storn and K. Price, "Differential evolution", J. Global Optim.
//                        11:341-359, 1997
//   sade                 J. Brest et al., "Self-adapting control parameters in differential
//                        evolution" (jDE), IEEE TEVC 10(6), 2006; iDE (S. M. Elsayed et al., 2011)
//   de1220               pagmo's DE with self-adapted F, CR and mutation variant (after jDE)
//   pso                  R. Poli, J. Kennedy and T. Blackwell, "Particle swarm optimization: an
//                        overview", Swarm Intelligence 1:33-57, 2007 (constriction: Clerc and
//                        Kennedy 2002)
//   pso_gen              the same, generational: a whole swarm per batch
//   sga                  a simple genetic algorithm (tournament or truncation selection;
//                        exponential, binomial, single-point or SBX crossover)
//   sea                  a simple (N+1) evolutionary algorithm
//   bee_colony           D. Karaboga and B. Basturk, artificial bee colony, J. Global Optim.
//                        39:459-471, 2007
//   gwo                  S. Mirjalili et al., "Grey wolf optimizer", Adv. Eng. Softw. 69, 2014
//   ihs                  M. Mahdavi et al., "An improved harmony search algorithm", Appl. Math.
//                        Comput. 188:1567-1579, 2007
//   simulated_annealing  A. Corana et al., "Minimizing multimodal functions of continuous
//                        variables with the simulated annealing algorithm", ACM TOMS 13(3), 1987
//   gaco                 M. Schlueter et al., "Extended ant colony optimization for non-convex
//                        mixed integer nonlinear programming", Comput. Oper. Res. 36(7), 2009
//   compass_search       T. G. Kolda, R. M. Lewis and V. Torczon, "Optimization by direct search",
//                        SIAM Review 45(3):385-482, 2003
//   mbh                  monotonic basin hopping (R. H. Leary, J. Global Optim. 18:367-383, 2000)
//                        around compass_search, pagmo's default local search for it
//
// The multi-objective nsga2, moead and nspso are members too, in optimizers/pagmo_mo_optimizer.h.
// Not offered: maco (multi-objective, for integer problems), cstrs_self_adaptive (constrained
// problems only), and pagmo's nlopt and ipopt wrappers (not compiled into Debian's libpagmo).
//
// How pagmo's traps are handled (see docs/optimizers.md (pagmo) and pagmo_adapter.cpp):
// - Budget: the adapter's problem evaluates every point through the Context, which throws at the
//   budget; the exception crosses pagmo (which has no catch on that path) to minimize(). The best
//   point is the Context's, since the population inside evolve() is lost.
// - Restarts: evolve() is called once per population, with enough generations for the whole
//   remaining budget; when it returns, the algorithm stopped by itself (ftol/xtol, compass range,
//   mbh's rounds, gaco's stops), and with `restarts` (the default) the run starts again from a
//   fresh population drawn from the run's generator. Every restart evaluates a new population,
//   so no loop can spin without spending (pagmo's cmaes returns with 0 evaluations on a flat
//   population).
// - Bounds: cmaes and xnes get force_bounds=true (pagmo's default samples outside the box); the
//   others keep their points inside by themselves.
// - Schedules: gwo's a, ihs's pitch and bandwidth, gaco's generation count and simulated
//   annealing's cooling run over the real number of generations (evaluations) the remaining
//   budget allows, not a nominal one.
// - Seeds: the population's and the algorithm's seeds are drawn from the run's generator, and
//   a fresh algorithm object runs each population.
// - Batching: with `batch` (the default) the initial populations and the generations of pso_gen
//   and gaco go through pagmo's member_bfe to the batch objective (Context::evaluate of a
//   PointSet), sequentially, so the budget boundary is deterministic (thread_bfe is not).
// - Alignment: pagmo's cmaes and xnes hold Eigen members whose destructors are inlined into the
//   caller; Debian's libpagmo is built for generic x86-64, so every pagmo include is in one
//   translation unit, pagmo_adapter.cpp, compiled without AVX, and this header includes none.

#include <cstddef>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "quadtune/optimizers/backends.h"
#include "quadtune/optimizers/choices.h"
#include "quadtune/optimizers/optimizer.h"
#include "quadtune/optimizers/registry.h"

namespace quadtune {

// Each member's own parameters: pagmo's constructor arguments with pagmo's defaults, less those
// the adapter sets (gen, memory, force_bounds, seed and the schedule lengths from the budget).
// kMinPopulation is what pagmo needs; kDefaultPopulation 0 means 4 + floor(3 ln n), Hansen's.

// The stopping tolerances of cmaes, xnes and the DE family (0 disables one).
struct PagmoTolerances {
  double ftol = 1e-6;
  double xtol = 1e-6;
  template <class Visitor>
  void visit_tolerances(Visitor& v) {
    v("ftol", ftol, "stop (and restart) when the population's f spread is below this");
    v("xtol", xtol, "stop (and restart) when the population's x spread is below this");
  }
  std::string validate_tolerances() const;
};

struct PagmoCmaes : PagmoTolerances {
  static constexpr const char* kName = "cmaes";
  static constexpr const char* kDescription = "CMA-ES (Hansen 2006), bounds forced";
  static constexpr std::size_t kMinPopulation = 5;
  static constexpr std::size_t kDefaultPopulation = 0;
  double cc = -1, cs = -1, c1 = -1, cmu = -1;  // -1: pagmo's automatic value
  double sigma0 = 0.5;                         // fraction of the box width
  template <class Visitor>
  void visit(Visitor& v) {
    v("cc", cc, "cumulation constant of C, in [0, 1]; -1: automatic");
    v("cs", cs, "cumulation constant of sigma, in [0, 1]; -1: automatic");
    v("c1", c1, "rank-one learning rate, in [0, 1]; -1: automatic");
    v("cmu", cmu, "rank-mu learning rate, in [0, 1]; -1: automatic");
    v("sigma0", sigma0, "initial step as a fraction of the box width, in (0, 1]");
    visit_tolerances(v);
  }
  std::string validate() const;
};

struct PagmoXnes : PagmoTolerances {
  static constexpr const char* kName = "xnes";
  static constexpr const char* kDescription =
      "exponential natural evolution strategy (Glasmachers et al. 2010), bounds forced";
  static constexpr std::size_t kMinPopulation = 4;
  static constexpr std::size_t kDefaultPopulation = 0;
  double eta_mu = -1, eta_sigma = -1, eta_b = -1, sigma0 = -1;  // -1: pagmo's automatic value
  template <class Visitor>
  void visit(Visitor& v) {
    v("eta_mu", eta_mu, "learning rate of the mean, in (0, 1]; -1: automatic");
    v("eta_sigma", eta_sigma, "learning rate of sigma, in (0, 1]; -1: automatic");
    v("eta_b", eta_b, "learning rate of the covariance, in (0, 1]; -1: automatic");
    v("sigma0", sigma0, "initial step as a fraction of the box width, in (0, 1]; -1: 0.5");
    visit_tolerances(v);
  }
  std::string validate() const;
};

struct PagmoDe : PagmoTolerances {
  static constexpr const char* kName = "de";
  static constexpr const char* kDescription = "differential evolution (Storn & Price 1997)";
  static constexpr std::size_t kMinPopulation = 5;
  static constexpr std::size_t kDefaultPopulation = 20;
  double F = 0.8;
  double CR = 0.9;
  unsigned variant = 2;  // DE/rand/1/exp
  template <class Visitor>
  void visit(Visitor& v) {
    v("F", F, "weight of the difference vector, in [0, 1]");
    v("CR", CR, "crossover probability, in [0, 1]");
    v("variant", variant, "mutation variant 1-10 (2: rand/1/exp, 7: rand/1/bin)");
    visit_tolerances(v);
  }
  std::string validate() const;
};

struct PagmoSade : PagmoTolerances {
  static constexpr const char* kName = "sade";
  static constexpr const char* kDescription =
      "self-adaptive DE, jDE (Brest et al. 2006) or iDE (Elsayed et al. 2011)";
  static constexpr std::size_t kMinPopulation = 7;
  static constexpr std::size_t kDefaultPopulation = 20;
  unsigned variant = 2;
  unsigned variant_adptv = 1;  // 1: jDE, 2: iDE
  template <class Visitor>
  void visit(Visitor& v) {
    v("variant", variant, "mutation variant 1-18");
    v("variant_adptv", variant_adptv, "self-adaptation: 1 jDE, 2 iDE");
    visit_tolerances(v);
  }
  std::string validate() const;
};

struct PagmoDe1220 : PagmoTolerances {
  static constexpr const char* kName = "de1220";
  static constexpr const char* kDescription =
      "DE with self-adapted F, CR and mutation variant (pagmo's de1220, after jDE)";
  static constexpr std::size_t kMinPopulation = 7;
  static constexpr std::size_t kDefaultPopulation = 20;
  std::string allowed_variants = "2,3,7,10,13,14,15,16";
  unsigned variant_adptv = 1;
  template <class Visitor>
  void visit(Visitor& v) {
    v("allowed_variants", allowed_variants, "comma-separated mutation variants, each 1-18");
    v("variant_adptv", variant_adptv, "self-adaptation: 1 jDE, 2 iDE");
    visit_tolerances(v);
  }
  std::string validate() const;
  std::vector<unsigned> variants() const;  // allowed_variants parsed; empty when invalid
};

// pso and pso_gen share pagmo's parameters.
struct PagmoSwarm {
  static constexpr std::size_t kMinPopulation = 2;  // pagmo's pso crashes with one particle
  static constexpr std::size_t kDefaultPopulation = 20;
  double omega = 0.7298;
  double eta1 = 2.05;
  double eta2 = 2.05;
  double max_vel = 0.5;
  unsigned variant = 5;  // constriction (Clerc & Kennedy 2002)
  unsigned neighb_type = 2;
  unsigned neighb_param = 4;
  template <class Visitor>
  void visit(Visitor& v) {
    v("omega", omega, "inertia weight or constriction factor, in [0, 1]");
    v("eta1", eta1, "cognitive acceleration, in [0, 4]");
    v("eta2", eta2, "social acceleration, in [0, 4]");
    v("max_vel", max_vel, "maximum velocity as a fraction of the box width, in (0, 1]");
    v("variant", variant, "velocity update 1-6 (5: constriction, 6: FIPS)");
    v("neighb_type", neighb_type, "topology: 1 gbest, 2 lbest ring, 3 von Neumann, 4 adaptive");
    v("neighb_param", neighb_param, "lbest: neighbours (at least 2); adaptive: out-degree");
  }
  std::string validate() const;
  std::string validate_population(std::size_t population) const;
};

struct PagmoPso : PagmoSwarm {
  static constexpr const char* kName = "pso";
  static constexpr const char* kDescription = "particle swarm (Poli, Kennedy & Blackwell 2007)";
};

struct PagmoPsoGen : PagmoSwarm {
  static constexpr const char* kName = "pso_gen";
  static constexpr const char* kDescription =
      "generational particle swarm, a whole swarm per batch (batched)";
};

struct PagmoSga {
  static constexpr const char* kName = "sga";
  static constexpr const char* kDescription = "simple genetic algorithm (pagmo's sga)";
  static constexpr std::size_t kMinPopulation = 2;
  static constexpr std::size_t kDefaultPopulation = 20;
  double cr = 0.9;
  double eta_c = 1.0;
  double m = 0.02;
  double param_m = 1.0;
  unsigned param_s = 2;
  std::string crossover = "exponential";
  std::string mutation = "polynomial";
  std::string selection = "tournament";
  template <class Visitor>
  void visit(Visitor& v) {
    v("cr", cr, "crossover probability, in [0, 1]");
    v("eta_c", eta_c, "SBX distribution index, in [1, 100]");
    v("m", m, "mutation probability, in [0, 1]");
    v("param_m", param_m,
      "polynomial mutation's distribution index in [1, 100], else the width in [0, 1]");
    v("param_s", param_s, "tournament size or truncation size, 1 to the population");
    v("crossover", crossover, "exponential, binomial, single or sbx (sbx: even population)");
    v("mutation", mutation, "polynomial, gaussian or uniform");
    v("selection", selection, "tournament or truncated");
  }
  std::string validate() const;
  std::string validate_population(std::size_t population) const;
};

struct PagmoSea {
  static constexpr const char* kName = "sea";
  static constexpr const char* kDescription = "simple (N+1) evolutionary algorithm";
  static constexpr std::size_t kMinPopulation = 1;
  static constexpr std::size_t kDefaultPopulation = 20;
  template <class Visitor>
  void visit(Visitor&) {}
  std::string validate() const { return ""; }
};

struct PagmoBeeColony {
  static constexpr const char* kName = "bee_colony";
  static constexpr const char* kDescription = "artificial bee colony (Karaboga & Basturk 2007)";
  static constexpr std::size_t kMinPopulation = 2;
  static constexpr std::size_t kDefaultPopulation = 20;
  unsigned limit = 20;
  template <class Visitor>
  void visit(Visitor& v) {
    v("limit", limit, "trials without improvement before a source is abandoned, at least 1");
  }
  std::string validate() const;
};

struct PagmoGwo {
  static constexpr const char* kName = "gwo";
  static constexpr const char* kDescription =
      "grey wolf optimizer (Mirjalili et al. 2014), schedule over the budget";
  static constexpr std::size_t kMinPopulation = 3;
  static constexpr std::size_t kDefaultPopulation = 20;
  template <class Visitor>
  void visit(Visitor&) {}
  std::string validate() const { return ""; }
};

struct PagmoIhs {
  static constexpr const char* kName = "ihs";
  static constexpr const char* kDescription =
      "improved harmony search (Mahdavi et al. 2007), schedule over the budget";
  static constexpr std::size_t kMinPopulation = 1;
  static constexpr std::size_t kDefaultPopulation = 20;
  double phmcr = 0.85;
  double ppar_min = 0.35;
  double ppar_max = 0.99;
  double bw_min = 1e-5;
  double bw_max = 1.0;
  template <class Visitor>
  void visit(Visitor& v) {
    v("phmcr", phmcr, "probability of choosing from memory, in [0, 1]");
    v("ppar_min", ppar_min, "initial pitch adjustment rate, in [0, ppar_max]");
    v("ppar_max", ppar_max, "final pitch adjustment rate, in [ppar_min, 1]");
    v("bw_min", bw_min, "final bandwidth (fraction of the box), positive");
    v("bw_max", bw_max, "initial bandwidth, at least bw_min");
  }
  std::string validate() const;
};

struct PagmoSimulatedAnnealing {
  static constexpr const char* kName = "simulated_annealing";
  static constexpr const char* kDescription =
      "simulated annealing (Corana et al. 1987), cooling over the budget";
  static constexpr std::size_t kMinPopulation = 1;
  static constexpr std::size_t kDefaultPopulation = 1;
  double Ts = 10.0;
  double Tf = 0.1;
  unsigned n_range_adj = 1;
  unsigned bin_size = 20;
  double start_range = 1.0;
  template <class Visitor>
  void visit(Visitor& v) {
    v("Ts", Ts, "starting temperature, positive");
    v("Tf", Tf, "final temperature, in (0, Ts]");
    v("n_range_adj", n_range_adj, "range adjustments per temperature, at least 1");
    v("bin_size", bin_size, "mutations per range adjustment, at least 1");
    v("start_range", start_range, "starting range as a fraction of the box, in (0, 1]");
  }
  std::string validate() const;
};

struct PagmoGaco {
  static constexpr const char* kName = "gaco";
  static constexpr const char* kDescription =
      "extended ant colony (Schlueter et al. 2009), schedule over the budget (batched)";
  static constexpr std::size_t kMinPopulation = 1;  // and at least ker
  static constexpr std::size_t kDefaultPopulation = 63;
  unsigned ker = 63;
  double q = 1.0;
  double oracle = 0.0;
  double acc = 0.01;
  unsigned threshold = 1;
  unsigned n_gen_mark = 7;
  unsigned impstop = 100000;
  unsigned evalstop = 100000;
  double focus = 0.0;
  template <class Visitor>
  void visit(Visitor& v) {
    v("ker", ker, "solution archive size, 1 to the population");
    v("q", q, "convergence speed (smaller is faster), positive");
    v("oracle", oracle, "oracle parameter of the penalty");
    v("acc", acc, "accuracy parameter, non-negative");
    v("threshold", threshold, "generation from which q is 0.01, at least 1 (capped at the last)");
    v("n_gen_mark", n_gen_mark, "convergence speed of the standard deviations, at least 1");
    v("impstop", impstop, "stop after this many generations without improvement; 0: never");
    v("evalstop", evalstop, "stop after this many generations without a better archive; 0: never");
    v("focus", focus, "focus parameter, non-negative");
  }
  std::string validate() const;
  std::string validate_population(std::size_t population) const;
};

// compass_search and mbh's local search share these.
struct PagmoCompass {
  double start_range = 0.1;
  double stop_range = 0.01;
  double reduction_coeff = 0.5;
  template <class Visitor>
  void visit_compass(Visitor& v) {
    v("start_range", start_range, "first step as a fraction of the box width, in (0, 1]");
    v("stop_range", stop_range, "stop (and restart) below this step, in [0, start_range)");
    v("reduction_coeff", reduction_coeff, "step reduction factor, in (0, 1)");
  }
  std::string validate_compass() const;
};

struct PagmoCompassSearch : PagmoCompass {
  static constexpr const char* kName = "compass_search";
  static constexpr const char* kDescription =
      "compass search (Kolda, Lewis & Torczon 2003) from the population's best, restarted";
  static constexpr std::size_t kMinPopulation = 1;
  static constexpr std::size_t kDefaultPopulation = 1;
  template <class Visitor>
  void visit(Visitor& v) {
    visit_compass(v);
  }
  std::string validate() const { return validate_compass(); }
};

struct PagmoMbh : PagmoCompass {
  static constexpr const char* kName = "mbh";
  static constexpr const char* kDescription =
      "monotonic basin hopping (Leary 2000) around compass_search";
  static constexpr std::size_t kMinPopulation = 1;
  static constexpr std::size_t kDefaultPopulation = 1;
  unsigned stop = 5;
  double perturb = 0.01;
  template <class Visitor>
  void visit(Visitor& v) {
    v("stop", stop, "rounds without improvement before it stops (and restarts), at least 1");
    v("perturb", perturb, "perturbation as a fraction of the box width, in (0, 1]");
    visit_compass(v);
  }
  std::string validate() const;
};

using PagmoAlgorithm =
    std::variant<PagmoCmaes, PagmoXnes, PagmoDe, PagmoSade, PagmoDe1220, PagmoPso, PagmoPsoGen,
                 PagmoSga, PagmoSea, PagmoBeeColony, PagmoGwo, PagmoIhs, PagmoSimulatedAnnealing,
                 PagmoGaco, PagmoCompassSearch, PagmoMbh>;

struct PagmoOptions {
  PagmoAlgorithm algorithm;    // the member, with its own parameters
  std::size_t population = 0;  // set to the member's default by PagmoOptimizer::defaults()
  Restarts restarts = Restarts::kRandom;
  bool batch = true;

  template <class Visitor>
  void visit(Visitor& v) {
    v("population", population,
      "population size (cmaes, xnes: 0 for 4 + floor(3 ln n)); one point for the "
      "single-point searches");
    v("restarts", restarts,
      "none, or random: restart from a fresh population when it stops, until the budget");
    v("batch", batch, "evaluate populations (and pso_gen's and gaco's generations) in batches");
    std::visit([&v](auto& a) { a.visit(v); }, algorithm);
  }
  std::string validate() const;
  std::string member() const;  // e.g. "de"
};

// The run itself, directly (pagmo_adapter.cpp, the only unit that calls pagmo): the library's
// backend (optimizers/backends.h).
Outcome run_pagmo(const PagmoOptimizer& optimizer, Context& context);

class PagmoOptimizer {
 public:
  static constexpr const char* kPrefix = "pagmo:";
  static constexpr const char* kName = "pagmo:<algorithm>";
  static constexpr const char* kDescription =
      "pagmo2's algorithms by name, under the exact budget, with restarts (Biscani & Izzo, pagmo2)";
  using Options = PagmoOptions;

  // `run`: the backend that runs it (optimizers/backends.h).
  explicit PagmoOptimizer(const Options& options, PagmoFunction run = &run_pagmo)
      : options_(options), run_(run) {}

  const Options& options() const { return options_; }
  std::string name() const { return kPrefix + options_.member(); }
  Outcome run(Context& context) const { return run_(*this, context); }

  // The member's default options; throws std::invalid_argument listing the members.
  static Options defaults(std::string_view member);
  static std::vector<std::string> member_names();
  // Each member as `quadtune list` shows it, with its options and their defaults.
  static std::vector<OptimizerInfo> member_infos();
  // The population a run uses on an n-dimensional problem.
  std::size_t population_size(std::size_t dimension) const;

 private:
  Options options_;
  PagmoFunction run_;
};

}  // namespace quadtune
