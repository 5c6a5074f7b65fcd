// Every optimizer that ships with quadtune: one line each, in the order `quadtune list` shows.

#include "optimizers/bat.h"
#ifdef QUADTUNE_HAVE_CERES
#include "optimizers/ceres_optimizer.h"
#endif
#include "optimizers/fpa.h"
#include "optimizers/fpa_yang.h"
#include "optimizers/genetic_algorithm.h"
#include "optimizers/pso.h"
#include "optimizers/random_search.h"
#include "optimizers/registry.h"

namespace quadtune {

OptimizerRegistry builtin_optimizers() {
  OptimizerRegistry registry;
  registry.add<Fpa>();
  registry.add<FpaYang>();
  registry.add<GeneticAlgorithm>();
  registry.add<ParticleSwarm>();
  registry.add<BatAlgorithm>();
  registry.add<RandomSearch>();
#ifdef QUADTUNE_HAVE_CERES
  registry.add<CeresNumeric>();
  registry.add<CeresAutodiff>();
#endif
  return registry;
}

}  // namespace quadtune
