#pragma once

// What the option checks of pagmo's members share (optimizers/pagmo_options.cpp for the
// single-objective ones, pagmo_mo_options.cpp for nsga2, moead and nspso): the little predicates
// their validate() functions are written in, and a member picked by its name out of a variant of
// member types (each with a kName). No pagmo header here.

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace quadtune::pagmo_checks {

inline bool in(double x, double low, double high) {
  return x >= low && x <= high;
}

// The first non-empty message, or "".
inline std::string first_error(std::initializer_list<std::string> errors) {
  for (const std::string& e : errors)
    if (!e.empty()) return e;
  return "";
}

inline std::string check(bool ok, const std::string& message) {
  return ok ? "" : message;
}

// Sets `member` to the alternative named `name` (default-constructed); false when none is.
template <class Variant, std::size_t I = 0>
bool emplace_named(std::string_view name, Variant& member) {
  if constexpr (I < std::variant_size_v<Variant>) {
    if (name != std::variant_alternative_t<I, Variant>::kName)
      return emplace_named<Variant, I + 1>(name, member);
    member.template emplace<I>();
    return true;
  }
  return false;
}

// Every alternative's name, in order.
template <class Variant, std::size_t I = 0>
void add_names(std::vector<std::string>& names) {
  if constexpr (I < std::variant_size_v<Variant>) {
    names.emplace_back(std::variant_alternative_t<I, Variant>::kName);
    add_names<Variant, I + 1>(names);
  }
}

}  // namespace quadtune::pagmo_checks
