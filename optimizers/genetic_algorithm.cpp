#include "optimizers/genetic_algorithm.h"

#include <algorithm>
#include <span>
#include <utility>
#include <vector>

#include "optimizers/ga_operators.h"
#include "optimizers/population.h"

namespace quadtune {

std::string GeneticAlgorithmOptions::validate() const {
  if (population < 2) return "population must be at least 2";
  if (!(crossover_probability >= 0.0 && crossover_probability <= 1.0))
    return "crossover_probability must be in [0, 1]";
  if (!(crossover_eta > 0.0)) return "crossover_eta must be positive";
  if (!(mutation_eta > 0.0)) return "mutation_eta must be positive";
  if (!(mutation_rate >= 0.0)) return "mutation_rate must not be negative";
  if (elites >= population) return "elites must be less than population";
  if (tournament_size < 1 || tournament_size > population)
    return "tournament_size must be between 1 and population";
  return "";
}

Outcome GeneticAlgorithm::run(Context& context) const {
  const std::size_t n = context.dimension();
  const std::span<const double> lower = context.lower();
  const std::span<const double> upper = context.upper();
  const double mutation_probability =
      std::min(1.0, options_.mutation_rate / static_cast<double>(n));
  Random& random = context.random();

  Population current(options_.population, n);
  Population next(options_.population, n);
  Population children(options_.population - options_.elites, n);
  std::vector<double> spare(n);  // the dropped second child of an odd count

  for (std::size_t i = 0; i < current.size(); ++i) sample_uniform(context, current.point(i));
  current.evaluate(context);
  context.end_generation();
  while (true) {
    for (std::size_t i = 0; i < children.size(); i += 2) {
      const std::span<double> child1 = children.point(i);
      const std::span<double> child2 = i + 1 < children.size() ? children.point(i + 1) : spare;
      const auto parent1 =
          current.point(tournament_select(random, current, options_.tournament_size));
      const auto parent2 =
          current.point(tournament_select(random, current, options_.tournament_size));
      if (random.uniform() < options_.crossover_probability) {
        sbx_crossover(random, parent1, parent2, lower, upper, options_.crossover_eta, child1,
                      child2);
      } else {
        std::ranges::copy(parent1, child1.begin());
        std::ranges::copy(parent2, child2.begin());
      }
      for (const std::span<double> child : {child1, child2})
        polynomial_mutation(random, child, lower, upper, options_.mutation_eta,
                            mutation_probability);
    }
    children.evaluate(context);
    keep_elites(current, children, options_.elites, next);
    std::swap(current, next);
    context.end_generation();
  }
}

}  // namespace quadtune
