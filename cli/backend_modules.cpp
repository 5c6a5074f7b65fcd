#include "quadtune/cli/backend_modules.h"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "quadtune/optimizers/context.h"

#ifndef QUADTUNE_MODULE_DIR
#define QUADTUNE_MODULE_DIR "../lib/quadtune"
#endif

namespace quadtune::cli {
namespace {

// The directory of the running program.
std::filesystem::path program_directory() {
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : program.parent_path();
}

}  // namespace

const void* load_backend_entry(const char* file_name, const char* symbol, const char* what) {
  static std::mutex mutex;
  static std::map<std::string, void*> handles;  // never closed: the backends run to the end
  const std::lock_guard<std::mutex> lock(mutex);
  void*& handle = handles[file_name];
  if (!handle) {
    const std::filesystem::path directory = program_directory();
    const std::vector<std::filesystem::path> places = {
        directory / file_name, (directory / QUADTUNE_MODULE_DIR / file_name).lexically_normal()};
    for (const std::filesystem::path& place : places) {
      std::error_code error;
      if (!std::filesystem::exists(place, error)) continue;
      handle = dlopen(place.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle)
        throw ImplementationUnavailable(std::string(what) + " cannot load " + place.string() +
                                        ": " + dlerror());
      break;
    }
    if (!handle)
      throw ImplementationUnavailable(std::string(what) + " need " + file_name +
                                      ", found neither in " + places[0].parent_path().string() +
                                      " nor in " + places[1].parent_path().string());
  }
  using Entry = const void* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, symbol));
  if (!entry)
    throw ImplementationUnavailable(std::string(what) + ": " + file_name + " has no " + symbol);
  return entry();
}

}  // namespace quadtune::cli
