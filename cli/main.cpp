// quadtune: the command-line tool (DESIGN.md section 5).

#include "cli/cli.h"

int main(int argc, char** argv) {
  const quadtune::OptimizerRegistry registry = quadtune::builtin_optimizers();
  return quadtune::run_cli(argc, argv, registry);
}
