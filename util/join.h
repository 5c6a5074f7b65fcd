#pragma once

// "a, b, c" from a range, for the "(valid: ...)" part of error messages; "a, b and c" for text.

#include <string>
#include <vector>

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

// "a", "a and b", "a, b and c".
inline std::string join_in_words(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

}  // namespace quadtune
