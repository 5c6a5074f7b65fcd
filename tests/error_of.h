#pragma once

// The message of the std::invalid_argument that f throws, or "" when it throws none.

#include <functional>
#include <stdexcept>
#include <string>

namespace quadtune::testing {

inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace quadtune::testing
