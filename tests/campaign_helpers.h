#pragma once

// Helpers shared by the campaign tests: the built-in optimizers, and an empty scratch folder.

#include <unistd.h>

#include <filesystem>
#include <string>

#include "optimizers/registry.h"

namespace quadtune::testing {

inline const OptimizerRegistry& builtin_registry() {
  static const OptimizerRegistry registry = builtin_optimizers();
  return registry;
}

// A path of the system's temporary folder, quadtune-<suite>-<pid>-<name>, with nothing there.
inline std::filesystem::path fresh_temp_dir(const std::string& suite, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("quadtune-" + suite + "-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace quadtune::testing
