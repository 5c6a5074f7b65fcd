#pragma once

// pagmo:nsga2, pagmo:moead and pagmo:nspso: pagmo2's multi-objective, box-bounded algorithms, as
// members of the pagmo:<algorithm> family (optimizers/pagmo_optimizer.h), run under quadtune's
// budget on a MultiObjectiveProblem. Sources:
//
//   nsga2  K. Deb, A. Pratap, S. Agarwal and T. Meyarivan, "A fast and elitist multiobjective
//          genetic algorithm: NSGA-II", IEEE TEVC 6(2):182-197, 2002
//   moead  H. Li and Q. Zhang, "Multiobjective optimization problems with complicated Pareto
//          sets, MOEA/D and NSGA-II", IEEE TEVC 13(2):284-302, 2009 (MOEA/D-DE)
//   nspso  X. Li, "A non-dominated sorting particle swarm optimizer for multiobjective
//          optimization", GECCO 2003
//
// The traps of pagmo:<algorithm> are handled as there (pagmo_optimizer.h), and these are theirs:
// - Budget and restarts: every evaluation goes through the MultiObjectiveContext, which throws at
//   the budget; evolve() gets generations enough for the whole remaining budget (none of the
//   three stops by itself), and restarts from a fresh population if it ever returns.
// - Schedules: nspso's inertia runs over m_gen, so it gets the real number of generations
//   (ceil(remaining / population)), not a nominal one.
// - Populations: nsga2 needs a multiple of 4 of at least 8 (pagmo: at least 5 and a multiple of
//   4); moead needs more members than neighbours; nspso at least 2 (its leader draw reads past a
//   one-member front). All three are checked before a run.
// - Batching: with `batch` (the default) the initial population and nsga2's and nspso's
//   generations go through pagmo's member_bfe to the batch objective, sequentially; moead
//   evaluates one point at a time (pagmo 2.18 has no batch form of it).
// - Seeds: the population's and the algorithm's seeds come from the run's generator, and a fresh
//   algorithm object runs each population (nspso keeps its velocities across evolve() calls).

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

struct PagmoNsga2 {
  static constexpr const char* kName = "nsga2";
  static constexpr const char* kDescription =
      "pagmo's NSGA-II (Deb et al. 2002), a generation per batch";
  double cr = 0.95;
  double eta_c = 10.0;
  double m = 0.01;
  double eta_m = 50.0;
  template <class Visitor>
  void visit(Visitor& v) {
    v("cr", cr, "crossover probability, in [0, 1)");
    v("eta_c", eta_c, "SBX distribution index, in [1, 100]");
    v("m", m, "mutation probability per coordinate, in [0, 1]");
    v("eta_m", eta_m, "polynomial mutation's distribution index, in [1, 100]");
  }
  std::string validate() const;
  std::string validate_population(std::size_t population) const;
};

struct PagmoMoead {
  static constexpr const char* kName = "moead";
  static constexpr const char* kDescription =
      "pagmo's MOEA/D-DE (Li & Zhang 2009), one point at a time";
  std::string weight_generation = "grid";
  std::string decomposition = "tchebycheff";
  unsigned neighbours = 20;
  double CR = 1.0;
  double F = 0.5;
  double eta_m = 20.0;
  double realb = 0.9;
  unsigned limit = 2;
  bool preserve_diversity = true;
  template <class Visitor>
  void visit(Visitor& v) {
    v("weight_generation", weight_generation, "grid, low discrepancy or random");
    v("decomposition", decomposition, "tchebycheff, weighted or bi");
    v("neighbours", neighbours, "weight vectors in a neighbourhood, 2 to population - 1");
    v("CR", CR, "DE crossover probability, in [0, 1]");
    v("F", F, "DE weight of the difference vector, in [0, 1]");
    v("eta_m", eta_m, "polynomial mutation's distribution index, non-negative");
    v("realb", realb, "chance of mating within the neighbourhood, in [0, 1]");
    v("limit", limit, "most members one child may replace (with preserve_diversity)");
    v("preserve_diversity", preserve_diversity, "Li and Zhang's two diversity mechanisms");
  }
  std::string validate() const;
  std::string validate_population(std::size_t population) const;
};

struct PagmoNspso {
  static constexpr const char* kName = "nspso";
  static constexpr const char* kDescription =
      "pagmo's non-dominated sorting PSO (Li 2003), a swarm per batch";
  double omega = 0.6;
  double c1 = 2.0;
  double c2 = 2.0;
  double chi = 1.0;
  double v_coeff = 0.5;
  unsigned leader_selection_range = 60;
  std::string diversity_mechanism = "crowding distance";
  template <class Visitor>
  void visit(Visitor& v) {
    v("omega", omega, "inertia weight, in [0, 1]");
    v("c1", c1, "cognitive acceleration, positive");
    v("c2", c2, "social acceleration, positive");
    v("chi", chi, "velocity scaling factor, positive");
    v("v_coeff", v_coeff, "maximum velocity as a fraction of the box width, in (0, 1]");
    v("leader_selection_range", leader_selection_range,
      "leaders drawn from this top % of the non-dominated members, 1 to 100");
    v("diversity_mechanism", diversity_mechanism, "crowding distance, niche count or max min");
  }
  std::string validate() const;
  std::string validate_population(std::size_t population) const;
};

using PagmoMoAlgorithm = std::variant<PagmoNsga2, PagmoMoead, PagmoNspso>;

struct PagmoMoOptions {
  PagmoMoAlgorithm algorithm;
  std::size_t population = 40;
  Restarts restarts = Restarts::kRandom;
  bool batch = true;

  template <class Visitor>
  void visit(Visitor& v) {
    v("population", population, "population size (nsga2: a multiple of 4, at least 8)");
    v("restarts", restarts,
      "none, or random: restart from a fresh population if it stops, until the budget");
    v("batch", batch, "evaluate populations (and nsga2's and nspso's generations) in batches");
    std::visit([&v](auto& a) { a.visit(v); }, algorithm);
  }
  std::string validate() const;
  std::string member() const;  // e.g. "nsga2"
};

// The run itself, directly (pagmo_adapter.cpp): the library's backend (optimizers/backends.h).
Outcome run_pagmo_multi(const PagmoMoOptimizer& optimizer, MultiObjectiveContext& context);

class PagmoMoOptimizer {
 public:
  static constexpr const char* kName = "pagmo:<multi-objective algorithm>";
  using Options = PagmoMoOptions;

  // `run`: the backend that runs it (optimizers/backends.h).
  explicit PagmoMoOptimizer(const Options& options, PagmoMultiFunction run = &run_pagmo_multi)
      : options_(options), run_(run) {}
  const Options& options() const { return options_; }
  std::string name() const;  // "pagmo:" + member
  Outcome run(MultiObjectiveContext& context) const { return run_(*this, context); }

  // Whether `member` is one of these (nsga2, moead, nspso).
  static bool is_member(std::string_view member);
  // The member's default options; throws std::invalid_argument for another name.
  static Options defaults(std::string_view member);
  // Each member as `quadtune list` shows it.
  static std::vector<OptimizerInfo> member_infos();

 private:
  Options options_;
  PagmoMultiFunction run_;
};

}  // namespace quadtune
