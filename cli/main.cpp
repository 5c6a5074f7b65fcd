// quadtune: the command-line tool (docs/cli.md). Built with QUADTUNE_TOOL_MODULES, it
// runs Ceres, pagmo and MPI from modules loaded when first used (cli/backend_modules.h).

#include "quadtune/cli/cli.h"
#ifdef QUADTUNE_TOOL_MODULES
#include "quadtune/cli/backend_modules.h"
#endif

int main(int argc, char** argv) {
#ifdef QUADTUNE_TOOL_MODULES
  const quadtune::OptimizerRegistry registry =
      quadtune::builtin_optimizers(quadtune::cli::module_backends());
  return quadtune::run_cli(argc, argv, registry, quadtune::cli::module_mpi());
#else
  const quadtune::OptimizerRegistry registry = quadtune::builtin_optimizers();
  return quadtune::run_cli(argc, argv, registry);
#endif
}
