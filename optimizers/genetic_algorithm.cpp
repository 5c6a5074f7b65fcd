#include "quadtune/optimizers/genetic_algorithm.h"

#include <algorithm>
#include <span>
#include <utility>
#include <vector>

#include "quadtune/optimizers/ga_operators.h"
#include "quadtune/optimizers/population.h"

namespace quadtune {

std::string GeneticAlgorithmOptions::validate() const {
  if (population < 2) return "population must be at least 2";
  if (const std::string error =
          variation_error(crossover_probability, crossover_eta, mutation_eta, mutation_rate);
      !error.empty())
    return error;
  if (elites >= population) return "elites must be less than population";
  if (tournament_size < 1 || tournament_size > population)
    return "tournament_size must be between 1 and population";
  return "";
}

Outcome GeneticAlgorithm::run(Context& context) const {
  const std::size_t n = context.dimension();
  const std::span<const double> lower = context.lower();
  const std::span<const double> upper = context.upper();
  const Variation variation = variation_of(options_, n);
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
      breed_pair(random, parent1, parent2, lower, upper, variation, child1, child2);
    }
    children.evaluate(context);
    keep_elites(current, children, options_.elites, next);
    std::swap(current, next);
    context.end_generation();
  }
}

}  // namespace quadtune
