#pragma once

// The optional backends, Ceres and pagmo, as a table of functions that the registry hands to the
// optimizers it makes (builtin_optimizers(backends), optimizers/registry.h). The library's own
// table, linked_backends(), runs each backend directly, linked into the program; a program can
// install another one instead, as the quadtune tool does to load each backend from a module of
// its own when it is first used (cli/backend_modules.h). An entry is null where quadtune was
// built without that backend, and builtin_optimizers() then registers none of its optimizers.

#include "quadtune/optimizers/optimizer.h"

namespace quadtune {

struct CeresOptions;          // optimizers/ceres_optimizer.h
enum class CeresDerivatives;  // optimizers/ceres_optimizer.h
class PagmoOptimizer;         // optimizers/pagmo_optimizer.h
class PagmoMoOptimizer;       // optimizers/pagmo_mo_optimizer.h

using CeresFunction = Outcome (*)(Context&, const CeresOptions&, CeresDerivatives);
using PagmoFunction = Outcome (*)(const PagmoOptimizer&, Context&);
using PagmoMultiFunction = Outcome (*)(const PagmoMoOptimizer&, MultiObjectiveContext&);

struct OptimizerBackends {
  CeresFunction ceres = nullptr;             // run_ceres: `ceres` and `ceres-autodiff`
  PagmoFunction pagmo = nullptr;             // run_pagmo: pagmo:<algorithm>
  PagmoMultiFunction pagmo_multi = nullptr;  // run_pagmo_multi: pagmo's nsga2, moead and nspso
};

// The backends this library was built with, run directly (optimizers/linked_backends.cpp). A
// program that refers to it links Ceres and pagmo.
const OptimizerBackends& linked_backends();

}  // namespace quadtune
