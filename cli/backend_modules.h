#pragma once

// The quadtune tool's backend modules: Ceres, pagmo and MPI, each with its libraries, are loaded
// when first used instead of at start-up. Linked at start-up they were most of a process's start
// (docs/benchmarks.md, start-up). The tool installs these tables in place of the library's own
// (linked_backends(), optimizers/backends.h; linked_mpi(), campaign/campaign_mpi.h): cli/main.cpp
// hands them to builtin_optimizers and run_cli. Every entry forwards to the same function in the
// backend's module (cli/backend_loaders.cpp), whose entry point returns the module's own table of
// the direct functions (cli/module_entry.cpp). The tool refers to no direct backend, so a static
// link leaves them and their libraries out (tests/tool/check_libraries.cmake checks it). The
// library (quadtune::quadtune) and every other program keep the backends linked directly.

namespace quadtune {
struct OptimizerBackends;  // optimizers/backends.h
struct MpiBackend;         // campaign/campaign_mpi.h
}  // namespace quadtune

namespace quadtune::cli {

// Ceres and pagmo from their modules (null entries for those quadtune was built without).
const OptimizerBackends& module_backends();
// MPI from its module; null without MPI. Its `launched` reads only the launcher's environment,
// so that asking never loads MPI.
const MpiBackend* module_mpi();

// The entry point `symbol` (an extern "C" function returning a pointer to the backend's table)
// of module `file_name`: the module beside the running program (the build tree), or in the
// module directory of the installed tool (QUADTUNE_MODULE_DIR relative to it). Loaded once per
// process, with every symbol bound at once (RTLD_NOW), so that an unusable module fails here.
// Throws ImplementationUnavailable (optimizers/context.h) with one line naming `what` (e.g. "the
// ceres optimizers") when the module is missing or does not load.
const void* load_backend_entry(const char* file_name, const char* symbol, const char* what);

}  // namespace quadtune::cli
