// Every optimizer that ships with quadtune: one line each.

#include "optimizers/random_search.h"
#include "optimizers/registry.h"

namespace quadtune {

OptimizerRegistry builtin_optimizers() {
  OptimizerRegistry registry;
  registry.add<RandomSearch>();
  return registry;
}

}  // namespace quadtune
