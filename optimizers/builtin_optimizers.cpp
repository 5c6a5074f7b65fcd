// Every optimizer that ships with quadtune: one line each.

#include "optimizers/genetic_algorithm.h"
#include "optimizers/random_search.h"
#include "optimizers/registry.h"

namespace quadtune {

OptimizerRegistry builtin_optimizers() {
  OptimizerRegistry registry;
  registry.add<RandomSearch>();
  registry.add<GeneticAlgorithm>();
  return registry;
}

}  // namespace quadtune
