// The test suite's registry of fuzz target bodies (tests/fuzz/fuzz_target.h).

#include <map>
#include <string>

#include "tests/fuzz/fuzz_target.h"

namespace quadtune::fuzz {
namespace {

std::map<std::string, Body, std::less<>>& targets() {
  static std::map<std::string, Body, std::less<>> all;
  return all;
}

}  // namespace

bool register_target(const char* name, Body body) {
  targets()[name] = body;
  return true;
}

Body find_target(std::string_view name) {
  const auto it = targets().find(name);
  return it == targets().end() ? nullptr : it->second;
}

}  // namespace quadtune::fuzz
