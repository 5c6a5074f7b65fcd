#pragma once

// "a, b, c" from a range, for the "(valid: ...)" part of error messages.

#include <string>

namespace quadtune {

template <class Range, class NameOf>
std::string join_names(const Range& items, NameOf name_of) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += ", ";
    out += name_of(item);
  }
  return out;
}

template <class Range>
std::string join_names(const Range& names) {
  return join_names(
      names, [](const auto& name) -> const auto& { return name; });
}

}  // namespace quadtune
