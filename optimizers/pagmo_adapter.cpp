// run_pagmo and run_pagmo_multi: the only translation unit that includes pagmo (tests/pagmo/ checks
// so).
//
// pagmo's cmaes and xnes hold Eigen members and declare no destructor, so theirs is inlined into
// whichever unit destroys one. Debian's libpagmo is compiled for generic x86-64, where Eigen uses
// plain malloc/free with 16-byte alignment; under -march=native (AVX-512) Eigen uses its own
// aligned allocator with an offset byte, and freeing libpagmo's block with it crashes
// (docs/optimizers.md, pagmo's alignment trap). CMakeLists.txt therefore compiles this unit with
// -march=x86-64-v2 -mno-avx appended, and the guard below refuses any build where Eigen here
// would not match libpagmo. No other unit may include pagmo: each would emit its own inline
// pagmo::cmaes::~cmaes, and the linker keeps one of them.

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/compass_search.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/mbh.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/nspso.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sea.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>

#include "quadtune/optimizers/pagmo_mo_optimizer.h"
#include "quadtune/optimizers/pagmo_optimizer.h"

// Eigen (included by cmaes.hpp) must allocate here as it does inside libpagmo: plain malloc, at
// most 16-byte alignment. AVX or AVX-512 raise the alignment; AddressSanitizer turns off
// EIGEN_MALLOC_ALREADY_ALIGNED unless it is defined (CMakeLists.txt does, for this unit).
#if defined(__AVX__) || EIGEN_MAX_ALIGN_BYTES > 16 || !EIGEN_MALLOC_ALREADY_ALIGNED
#error "pagmo_adapter.cpp must be compiled as Debian's libpagmo is: without AVX, Eigen on malloc"
#endif

namespace quadtune {
namespace {

std::size_t objectives_of(const Context&) {
  return 1;
}
std::size_t objectives_of(const MultiObjectiveContext& context) {
  return context.objective_count();
}

// pagmo's problem: every point through the run's Context (or MultiObjectiveContext), which counts
// the budget, records the best (or the front) and throws BudgetExhausted (or StopRequested) from
// inside evolve(). pagmo copies its problem, so this holds a pointer; it is not thread-safe,
// which keeps pagmo's thread_bfe away.
template <class AnyContext>
class ContextProblem {
 public:
  ContextProblem() = default;  // pagmo requires it
  explicit ContextProblem(AnyContext* context) : context_(context) {}

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    pagmo::vector_double f(objectives_of(*context_));
    if constexpr (std::is_same_v<AnyContext, Context>)
      f[0] = context_->evaluate(x);
    else
      context_->evaluate(x, f);
    return f;
  }
  // One batch through the problem's batch objective; at the budget, the points that fit are
  // evaluated and recorded, then BudgetExhausted is thrown (Context::evaluate).
  pagmo::vector_double batch_fitness(const pagmo::vector_double& points) const {
    const std::size_t n = context_->dimension();
    pagmo::vector_double f(points.size() / n * objectives_of(*context_));
    context_->evaluate(PointSet{points, n}, f);
    return f;
  }
  pagmo::vector_double::size_type get_nobj() const { return objectives_of(*context_); }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {context_->lower(), context_->upper()};
  }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }
  std::string get_name() const { return context_->problem().name; }

 private:
  AnyContext* context_ = nullptr;
};

unsigned clamp_unsigned(std::size_t n) {
  return static_cast<unsigned>(std::min<std::size_t>(n, UINT_MAX));
}

std::size_t ceil_div(std::size_t a, std::size_t b) {
  return (a + b - 1) / b;
}

// What one evolve() call gets from the budget: generations enough to spend all that remains,
// so that evolve() returns only when the algorithm stops by itself.
struct Run {
  std::size_t remaining;   // evaluations left after the initial population
  std::size_t population;  // its size
  std::size_t dimension;
  unsigned seed;            // the algorithm's, from the run's generator
  const pagmo::bfe* batch;  // pso_gen's and gaco's batch evaluator, or null
  unsigned any_generations() const { return clamp_unsigned(remaining); }  // >= 1 eval per gen
  unsigned generations_of(std::size_t evaluations_per_generation) const {
    return clamp_unsigned(
        std::max<std::size_t>(1, ceil_div(remaining, evaluations_per_generation)));
  }
};

pagmo::algorithm make(const PagmoCmaes& a, const Run& r) {
  return pagmo::algorithm(pagmo::cmaes(r.any_generations(), a.cc, a.cs, a.c1, a.cmu, a.sigma0,
                                       a.ftol, a.xtol, /*memory=*/false, /*force_bounds=*/true,
                                       r.seed));
}
pagmo::algorithm make(const PagmoXnes& a, const Run& r) {
  return pagmo::algorithm(pagmo::xnes(r.any_generations(), a.eta_mu, a.eta_sigma, a.eta_b, a.sigma0,
                                      a.ftol, a.xtol, /*memory=*/false,
                                      /*force_bounds=*/true, r.seed));
}
pagmo::algorithm make(const PagmoDe& a, const Run& r) {
  return pagmo::algorithm(
      pagmo::de(r.any_generations(), a.F, a.CR, a.variant, a.ftol, a.xtol, r.seed));
}
pagmo::algorithm make(const PagmoSade& a, const Run& r) {
  return pagmo::algorithm(pagmo::sade(r.any_generations(), a.variant, a.variant_adptv, a.ftol,
                                      a.xtol, /*memory=*/false, r.seed));
}
pagmo::algorithm make(const PagmoDe1220& a, const Run& r) {
  return pagmo::algorithm(pagmo::de1220(r.any_generations(), a.variants(), a.variant_adptv, a.ftol,
                                        a.xtol, /*memory=*/false, r.seed));
}
pagmo::algorithm make(const PagmoPso& a, const Run& r) {
  return pagmo::algorithm(pagmo::pso(r.any_generations(), a.omega, a.eta1, a.eta2, a.max_vel,
                                     a.variant, a.neighb_type, a.neighb_param, /*memory=*/false,
                                     r.seed));
}
pagmo::algorithm make(const PagmoPsoGen& a, const Run& r) {
  pagmo::pso_gen pso(r.any_generations(), a.omega, a.eta1, a.eta2, a.max_vel, a.variant,
                     a.neighb_type, a.neighb_param, /*memory=*/false, r.seed);
  if (r.batch != nullptr) pso.set_bfe(*r.batch);
  return pagmo::algorithm(std::move(pso));
}
pagmo::algorithm make(const PagmoSga& a, const Run& r) {
  return pagmo::algorithm(pagmo::sga(r.any_generations(), a.cr, a.eta_c, a.m, a.param_m, a.param_s,
                                     a.crossover, a.mutation, a.selection, r.seed));
}
pagmo::algorithm make(const PagmoSea&, const Run& r) {
  return pagmo::algorithm(pagmo::sea(r.any_generations(), r.seed));
}
pagmo::algorithm make(const PagmoBeeColony& a, const Run& r) {
  return pagmo::algorithm(pagmo::bee_colony(r.any_generations(), a.limit, r.seed));
}
// gwo's a = 2 - 2 gen / m_gen (Mirjalili et al., eq. 3.3) must reach 0 at the budget.
pagmo::algorithm make(const PagmoGwo&, const Run& r) {
  return pagmo::algorithm(pagmo::gwo(r.generations_of(r.population), r.seed));
}
// ihs's pitch adjustment rate and bandwidth move from ppar_min, bw_max to ppar_max, bw_min over
// m_gen generations of one evaluation each (Mahdavi et al., eq. 4-5).
pagmo::algorithm make(const PagmoIhs& a, const Run& r) {
  return pagmo::algorithm(
      pagmo::ihs(r.generations_of(1), a.phmcr, a.ppar_min, a.ppar_max, a.bw_min, a.bw_max, r.seed));
}
// Each temperature costs n_range_adj * bin_size * n evaluations; enough temperatures to cover
// the budget cool from Ts to Tf over it.
pagmo::algorithm make(const PagmoSimulatedAnnealing& a, const Run& r) {
  const std::size_t per_temperature =
      static_cast<std::size_t>(a.n_range_adj) * a.bin_size * r.dimension;
  return pagmo::algorithm(pagmo::simulated_annealing(a.Ts, a.Tf, r.generations_of(per_temperature),
                                                     a.n_range_adj, a.bin_size, a.start_range,
                                                     r.seed));
}
pagmo::algorithm make(const PagmoGaco& a, const Run& r) {
  const unsigned generations = r.generations_of(r.population);
  pagmo::gaco gaco(generations, a.ker, a.q, a.oracle, a.acc, std::min(a.threshold, generations),
                   a.n_gen_mark, a.impstop, a.evalstop, a.focus, /*memory=*/false, r.seed);
  if (r.batch != nullptr) gaco.set_bfe(*r.batch);
  return pagmo::algorithm(std::move(gaco));
}
pagmo::compass_search compass(const PagmoCompass& a, const Run& r) {
  return pagmo::compass_search(clamp_unsigned(r.remaining), a.start_range, a.stop_range,
                               a.reduction_coeff);
}
pagmo::algorithm make(const PagmoCompassSearch& a, const Run& r) {
  return pagmo::algorithm(compass(a, r));
}
pagmo::algorithm make(const PagmoMbh& a, const Run& r) {
  return pagmo::algorithm(pagmo::mbh(compass(a, r), a.stop, a.perturb, r.seed));
}

// The multi-objective members: none stops by itself, so each gets generations for the whole
// remaining budget; nspso's inertia schedule runs over exactly those (one swarm per generation).
pagmo::algorithm make(const PagmoNsga2& a, const Run& r) {
  pagmo::nsga2 nsga2(r.generations_of(r.population), a.cr, a.eta_c, a.m, a.eta_m, r.seed);
  if (r.batch != nullptr) nsga2.set_bfe(*r.batch);
  return pagmo::algorithm(std::move(nsga2));
}
pagmo::algorithm make(const PagmoMoead& a, const Run& r) {
  return pagmo::algorithm(pagmo::moead(r.generations_of(r.population), a.weight_generation,
                                       a.decomposition, a.neighbours, a.CR, a.F, a.eta_m, a.realb,
                                       a.limit, a.preserve_diversity, r.seed));
}
pagmo::algorithm make(const PagmoNspso& a, const Run& r) {
  pagmo::nspso nspso(r.generations_of(r.population), a.omega, a.c1, a.c2, a.chi, a.v_coeff,
                     a.leader_selection_range, a.diversity_mechanism, /*memory=*/false, r.seed);
  if (r.batch != nullptr) nspso.set_bfe(*r.batch);
  return pagmo::algorithm(std::move(nspso));
}

template <class AnyContext>
unsigned draw_seed(AnyContext& context) {
  return static_cast<unsigned>(context.random().next() >> 32);
}

// The driver of both kinds of run: populations evolved until the budget ends the run from inside
// the context, each population with fresh seeds and a fresh algorithm (make_algorithm(run)).
template <class AnyContext, class MakeAlgorithm>
Outcome evolve_with_restarts(AnyContext& context, const pagmo::problem& problem,
                             std::size_t population_size, bool batched, Restarts restarts,
                             const std::string& name, MakeAlgorithm&& make_algorithm) {
  std::optional<pagmo::bfe> batch;
  if (batched) batch.emplace(pagmo::member_bfe{});
  while (true) {
    const std::size_t before = context.evaluations();
    // Both seeds come from the run's generator, in a fixed order; a fresh algorithm object
    // runs each population (pagmo's generators advance across evolve() calls).
    const unsigned population_seed = draw_seed(context);
    const unsigned algorithm_seed = draw_seed(context);
    // Evaluates the population through the problem; the budget may end the run right here.
    const pagmo::population population =
        batch ? pagmo::population(problem, *batch, population_size, population_seed)
              : pagmo::population(problem, population_size, population_seed);
    if (context.remaining() == 0) throw BudgetExhausted{};
    const Run run{context.remaining(), population_size, context.dimension(), algorithm_seed,
                  batch ? &*batch : nullptr};
    const pagmo::algorithm algorithm = make_algorithm(run);
    algorithm.evolve(population);
    // evolve() had generations for the whole budget: it returned because it stopped by itself.
    if (context.remaining() == 0) throw BudgetExhausted{};
    // Cannot happen, since every population costs evaluations; kept so that no loop can spin.
    if (context.evaluations() == before)
      return {Termination::kFailed, name + ": a restart evaluated nothing"};
    if (restarts == Restarts::kNone)
      return {Termination::kConverged, name + ": stopped by itself with " +
                                           std::to_string(context.remaining()) +
                                           " evaluations left"};
    context.add_restart();
  }
}

}  // namespace

Outcome run_pagmo(const PagmoOptimizer& optimizer, Context& context) {
  const PagmoOptions& options = optimizer.options();
  return evolve_with_restarts(context, pagmo::problem{ContextProblem<Context>{&context}},
                              optimizer.population_size(context.dimension()), options.batch,
                              options.restarts, optimizer.name(), [&options](const Run& run) {
                                return std::visit([&run](const auto& a) { return make(a, run); },
                                                  options.algorithm);
                              });
}

Outcome run_pagmo_multi(const PagmoMoOptimizer& optimizer, MultiObjectiveContext& context) {
  const PagmoMoOptions& options = optimizer.options();
  return evolve_with_restarts(
      context, pagmo::problem{ContextProblem<MultiObjectiveContext>{&context}}, options.population,
      options.batch, options.restarts, optimizer.name(), [&options](const Run& run) {
        return std::visit([&run](const auto& a) { return make(a, run); }, options.algorithm);
      });
}

}  // namespace quadtune
