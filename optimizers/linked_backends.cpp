// The library's own backend table, and the registry that uses it (optimizers/backends.h). In a
// file of its own, so that a program that installs other backends (the quadtune tool) does not
// refer to the direct ones, and a static link leaves them and their libraries out.

#include "quadtune/optimizers/backends.h"
#ifdef QUADTUNE_HAVE_CERES
#include "quadtune/optimizers/ceres_optimizer.h"
#endif
#ifdef QUADTUNE_HAVE_PAGMO
#include "quadtune/optimizers/pagmo_mo_optimizer.h"
#include "quadtune/optimizers/pagmo_optimizer.h"
#endif
#include "quadtune/optimizers/registry.h"

namespace quadtune {

const OptimizerBackends& linked_backends() {
  static const OptimizerBackends backends{
#ifdef QUADTUNE_HAVE_CERES
      .ceres = &run_ceres,
#endif
#ifdef QUADTUNE_HAVE_PAGMO
      .pagmo = &run_pagmo,
      .pagmo_multi = &run_pagmo_multi,
#endif
  };
  return backends;
}

OptimizerRegistry builtin_optimizers() {
  return builtin_optimizers(linked_backends());
}

}  // namespace quadtune
