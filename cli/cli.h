#pragma once

// Extension API: an out-of-tree optimizer includes this as <quadtune/cli/cli.h>
// (docs/optimizers.md).
//
// The whole `quadtune` command line as a library call, so that a program of a user's own can
// register its optimizers and get every subcommand for them:
//
//   int main(int argc, char** argv) {
//     quadtune::OptimizerRegistry registry = quadtune::builtin_optimizers();
//     registry.add<MyOptimizer>();
//     return quadtune::run_cli(argc, argv, registry);
//   }

#include "quadtune/optimizers/registry.h"

namespace quadtune {

struct MpiBackend;  // campaign/campaign_mpi.h

// Parses and runs one subcommand; returns the exit status (2 for bad input). `mpi` is how
// `quadtune campaign` runs under an MPI launcher (null: as a single process, as without MPI).
int run_cli(int argc, char** argv, const OptimizerRegistry& registry, const MpiBackend* mpi);

#ifdef QUADTUNE_HAVE_MPI
const MpiBackend& linked_mpi();  // campaign/campaign_mpi.h
#endif

// The same with the MPI linked into the library, where it was built with MPI.
inline int run_cli(int argc, char** argv, const OptimizerRegistry& registry) {
#ifdef QUADTUNE_HAVE_MPI
  return run_cli(argc, argv, registry, &linked_mpi());
#else
  return run_cli(argc, argv, registry, nullptr);
#endif
}

}  // namespace quadtune
