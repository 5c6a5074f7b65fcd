// The entry point of one of the quadtune tool's backend modules (cli/backend_modules.h): the
// module's table of its backend's direct functions. Compiled into each module with the backend's
// sources and QUADTUNE_CERES_ENTRY, QUADTUNE_PAGMO_ENTRY or QUADTUNE_MPI_ENTRY; everything else
// in a module is hidden.

#include "quadtune/optimizers/backends.h"
#if defined(QUADTUNE_CERES_ENTRY)
#include "quadtune/optimizers/ceres_optimizer.h"
#elif defined(QUADTUNE_PAGMO_ENTRY)
#include "quadtune/optimizers/pagmo_mo_optimizer.h"
#include "quadtune/optimizers/pagmo_optimizer.h"
#elif defined(QUADTUNE_MPI_ENTRY)
#include "quadtune/campaign/campaign_mpi.h"
#endif

#if defined(QUADTUNE_CERES_ENTRY)
extern "C" [[gnu::visibility("default")]] const quadtune::OptimizerBackends*
quadtune_ceres_backend() {
  static const quadtune::OptimizerBackends backends{.ceres = &quadtune::run_ceres};
  return &backends;
}
#elif defined(QUADTUNE_PAGMO_ENTRY)
extern "C" [[gnu::visibility("default")]] const quadtune::OptimizerBackends*
quadtune_pagmo_backend() {
  static const quadtune::OptimizerBackends backends{.pagmo = &quadtune::run_pagmo,
                                                    .pagmo_multi = &quadtune::run_pagmo_multi};
  return &backends;
}
#elif defined(QUADTUNE_MPI_ENTRY)
extern "C" [[gnu::visibility("default")]] const quadtune::MpiBackend* quadtune_mpi_backend() {
  return &quadtune::linked_mpi();
}
#endif
