#pragma once

// `ga`: a real-coded, elitist genetic algorithm with binary tournament selection, simulated binary
// crossover and polynomial mutation (the operators in optimizers/ga_operators.h).
//
//   K. Deb, R. B. Agrawal, "Simulated binary crossover for continuous search space", Complex
//   Systems 9(2), 115-148, 1995 (SBX).
//   K. Deb, M. Goyal, "A combined genetic adaptive search (GeneAS) for engineering design",
//   Computer Science and Informatics 26(4), 30-45, 1996 (polynomial mutation).
//   K. Deb, "An efficient constraint handling method for genetic algorithms", Computer Methods in
//   Applied Mechanics and Engineering 186, 311-338, 2000 (a real-parameter GA built from binary
//   tournaments, SBX and polynomial mutation).
//   K. Deb, A. Pratap, S. Agarwal, T. Meyarivan, "A fast and elitist multiobjective genetic
//   algorithm: NSGA-II", IEEE Trans. Evolutionary Computation 6(2), 182-197, 2002, whose reference
//   code gives the bounded forms of both operators used here, and the usual p_c = 0.9, p_m = 1/D.
//   pagmo2's sbx_crossover and polynomial_mutation (pagmo/utils/genetic_operators.hpp) are the same
//   operators.
//
// One generation: `population - elites` children are bred from the current population (two
// parents by tournament; with probability crossover_probability they are crossed by SBX, else
// copied; each child is then mutated coordinate by coordinate with probability
// min(1, mutation_rate / D)), evaluated as one batch, and the next population is the `elites` best
// of the current one, unchanged, plus every child. The first population is uniform in the box.
// An odd number of children drops the second child of the last pair.
//
// Bounds: both operators are the bounded variants, whose distributions are confined to the box,
// so every child lies inside it; each is clamped into the box as a final guard against rounding.
//
// The run never stops by itself: it ends when the budget is spent or an observer stops it.

#include <cstddef>
#include <string>

#include "quadtune/optimizers/optimizer.h"

namespace quadtune {

struct GeneticAlgorithmOptions {
  std::size_t population = 50;
  double crossover_probability = 0.9;  // p_c, per pair of parents
  double crossover_eta = 15.0;         // eta_c, SBX's distribution index
  double mutation_eta = 20.0;          // eta_m, polynomial mutation's distribution index
  // The expected number of coordinates mutated per child: p_m = min(1, mutation_rate / D), so the
  // default is Deb's p_m = 1/D in every dimension. 0 disables mutation.
  double mutation_rate = 1.0;
  // Members carried over unchanged: 2 keeps the best points found and, with the default
  // population, leaves an even number of children (24 full pairs).
  std::size_t elites = 2;
  std::size_t tournament_size = 2;  // binary tournament

  template <class Visitor>
  void visit(Visitor& v) {
    v("population", population, "members per generation");
    v("crossover_probability", crossover_probability, "probability that a pair is crossed (SBX)");
    v("crossover_eta", crossover_eta, "SBX distribution index (larger: children nearer parents)");
    v("mutation_eta", mutation_eta, "polynomial mutation index (larger: smaller steps)");
    v("mutation_rate", mutation_rate,
      "expected coordinates mutated per child: p_m = min(1, mutation_rate / D)");
    v("elites", elites, "best members kept unchanged in each generation");
    v("tournament_size", tournament_size, "members drawn per tournament (2: binary)");
  }
  std::string validate() const;
};

class GeneticAlgorithm {
 public:
  static constexpr const char* kName = "ga";
  static constexpr const char* kDescription =
      "real-coded elitist genetic algorithm: binary tournament, SBX and polynomial mutation (Deb "
      "& Agrawal 1995, Deb & Goyal 1996)";
  using Options = GeneticAlgorithmOptions;

  explicit GeneticAlgorithm(const Options& options) : options_(options) {}
  const Options& options() const { return options_; }
  Outcome run(Context& context) const;

 private:
  Options options_;
};

}  // namespace quadtune
