#pragma once

// The quadtune tool's backend modules: Ceres, pagmo and MPI, each with its libraries, are loaded
// when first used instead of at start-up (cli/backend_loaders.cpp). Linked at start-up they were
// most of a process's start: 20 ms of `quadtune --version`'s 21 ms here (36 shared libraries),
// against 6 ms without them, which made a whole `quadtune simulate` slower than the plain loop.
// The library (quadtune::quadtune) and every other program keep them linked directly.

namespace quadtune::cli {

// The entry point `symbol` (an extern "C" function returning a pointer to the backend's table)
// of module `file_name`: the module beside the running program (the build tree), or in the
// module directory of the installed tool (QUADTUNE_MODULE_DIR relative to it). Loaded once per
// process, with every symbol bound at once (RTLD_NOW), so that an unusable module fails here.
// Throws ImplementationUnavailable (optimizers/context.h) with one line naming `what` (e.g. "the
// ceres optimizers") when the module is missing or does not load.
const void* load_backend_entry(const char* file_name, const char* symbol, const char* what);

}  // namespace quadtune::cli
