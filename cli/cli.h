#pragma once

// The whole `quadtune` command line as a library call, so that a program of a user's own can
// register its optimizers and get every subcommand for them:
//
//   int main(int argc, char** argv) {
//     quadtune::OptimizerRegistry registry = quadtune::builtin_optimizers();
//     registry.add<MyOptimizer>();
//     return quadtune::run_cli(argc, argv, registry);
//   }

#include "optimizers/registry.h"

namespace quadtune {

// Parses and runs one subcommand; returns the exit status (2 for bad input).
int run_cli(int argc, char** argv, const OptimizerRegistry& registry);

}  // namespace quadtune
