// What the environment says of an MPI launcher (campaign/campaign_mpi.h): no MPI call, so that
// the quadtune tool reads it without loading its MPI module.

#include <cstdlib>
#include <initializer_list>

#include "quadtune/campaign/campaign_mpi.h"

namespace quadtune::mpi {
namespace {

// The first of `names` set in the environment, or null.
const char* first_variable(std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (const char* value = std::getenv(name)) return value;
  return nullptr;
}

}  // namespace

bool launcher_environment() {
  // Open MPI, MPICH's Hydra, and PMIx launchers (Slurm's srun --mpi=pmix, Open MPI's prterun).
  return first_variable({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) != nullptr;
}

int launcher_rank() {
  const char* rank = first_variable({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"});
  return rank ? std::atoi(rank) : 0;
}

}  // namespace quadtune::mpi
