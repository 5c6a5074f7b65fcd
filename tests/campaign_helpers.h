#pragma once

// Helpers shared by the campaign tests: the built-in optimizers, and an empty scratch folder.

#include <unistd.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "quadtune/optimizers/registry.h"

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

// A record without what depends on how the campaign ran rather than on the runs: its wall time,
// the optimizer's CPU time, the lanes' part of its cost (only with lane sharing) and its held-out
// test's wall time.
template <class Json>
void erase_timings(Json& record) {
  record.erase("wall_s");
  if (record.contains("cost")) {
    record["cost"].erase("optimizer_cpu_s");
    record["cost"].erase("lanes");
  }
  if (record.contains("held_out")) record["held_out"].erase("seconds");
}

}  // namespace quadtune::testing
