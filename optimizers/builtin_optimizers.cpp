// Every optimizer that ships with quadtune: one line each.

#include "optimizers/bat.h"
#include "optimizers/pso.h"
#include "optimizers/random_search.h"
#include "optimizers/registry.h"

namespace quadtune {

OptimizerRegistry builtin_optimizers() {
  OptimizerRegistry registry;
  registry.add<RandomSearch>();
  registry.add<ParticleSwarm>();
  registry.add<BatAlgorithm>();
  return registry;
}

}  // namespace quadtune
