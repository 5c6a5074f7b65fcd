#pragma once

// `nsga2`: the non-dominated sorting genetic algorithm II of Deb, Pratap, Agarwal & Meyarivan, "A
// fast and elitist multiobjective genetic algorithm: NSGA-II", IEEE Trans. Evolutionary
// Computation 6(2), 182-197, 2002, with its real-coded operators: simulated binary crossover and
// polynomial mutation in the bounded forms of Deb's reference code (optimizers/ga_operators.h,
// shared with `ga`).
//
// One generation: the current population P (size N) is ranked by the fast non-dominated sort and
// the crowding distance within each front; N children are bred, each pair from two parents chosen
// by binary tournaments under the crowded-comparison operator (lower rank wins, then the larger
// crowding distance, then the first drawn), crossed by SBX with probability crossover_probability
// (else copied) and mutated coordinate by coordinate with probability min(1, mutation_rate / D);
// the children are evaluated as one batch; and the next P is the best N of P and the children
// together: whole fronts while they fit, then the last front's members by decreasing crowding
// distance (ties to the earlier member). The first P is uniform in the box. An odd N drops the
// second child of the last pair.
//
// Defaults are the paper's (section V): p_c = 0.9, p_m = 1/D, eta_c = eta_m = 20. The population
// (100 in the paper) is 40 here, for budgets of a few thousand evaluations.
//
// Bounds: both operators stay inside the box. The run never stops by itself: it ends when the
// budget is spent or an observer stops it.

#include <cstddef>
#include <string>

#include "quadtune/optimizers/optimizer.h"

namespace quadtune {

struct Nsga2Options {
  std::size_t population = 40;
  double crossover_probability = 0.9;
  double crossover_eta = 20.0;
  double mutation_eta = 20.0;
  double mutation_rate = 1.0;  // p_m = min(1, mutation_rate / D); 0 disables mutation

  template <class Visitor>
  void visit(Visitor& v) {
    v("population", population, "members per generation (N), at least 4");
    v("crossover_probability", crossover_probability, "probability that a pair is crossed (SBX)");
    v("crossover_eta", crossover_eta, "SBX distribution index (larger: children nearer parents)");
    v("mutation_eta", mutation_eta, "polynomial mutation index (larger: smaller steps)");
    v("mutation_rate", mutation_rate,
      "expected coordinates mutated per child: p_m = min(1, mutation_rate / D)");
  }
  std::string validate() const;
};

class Nsga2 {
 public:
  static constexpr const char* kName = "nsga2";
  static constexpr const char* kDescription =
      "NSGA-II: non-dominated sorting, crowding distance, SBX and polynomial mutation, a "
      "generation per batch (Deb et al. 2002)";
  using Options = Nsga2Options;

  explicit Nsga2(const Options& options) : options_(options) {}
  const Options& options() const { return options_; }
  Outcome run(MultiObjectiveContext& context) const;

 private:
  Options options_;
};

}  // namespace quadtune
