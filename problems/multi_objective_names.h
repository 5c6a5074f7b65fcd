#pragma once

// The names of the multi-objective problems, apart from the problems themselves so that the
// campaign config's parser can tell the kinds apart without the plant (tests/fuzz/): `mo:P` for
// any quadrotor problem P (problems/multi_objective_problems.h) and the multi-objective test
// functions zdt1:N and zdt2:N (optimizers/mo_test_functions.h).

#include <string_view>

#include "quadtune/optimizers/mo_test_functions.h"

namespace quadtune {

inline constexpr std::string_view kMultiObjectivePrefix = "mo:";

// Whether `name` names a multi-objective problem (well formed or not).
inline bool is_multi_objective_problem_name(std::string_view name) {
  return name.starts_with(kMultiObjectivePrefix) || is_mo_test_function_name(name);
}

}  // namespace quadtune
