// Every optimizer that ships with quadtune: one line each.

#include "optimizers/fpa.h"
#include "optimizers/fpa_yang.h"
#include "optimizers/random_search.h"
#include "optimizers/registry.h"

namespace quadtune {

OptimizerRegistry builtin_optimizers() {
  OptimizerRegistry registry;
  registry.add<Fpa>();
  registry.add<FpaYang>();
  registry.add<RandomSearch>();
  return registry;
}

}  // namespace quadtune
