#pragma once

// What both optimizer suites share (tests/test_optimizer_suite.cpp,
// tests/test_multi_objective_suite.cpp): the standard case that every listed set of option
// assignments, and an unknown key, is refused with std::invalid_argument; and a case's test name.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/optimizers/registry.h"
#include "quadtune/util/join.h"

namespace quadtune::testing {

inline void expect_invalid_options_rejected(
    const std::string& optimizer, const std::vector<std::vector<OptionAssignment>>& invalid) {
  const OptimizerRegistry registry = builtin_optimizers();
  ASSERT_FALSE(invalid.empty()) << "list at least one invalid option";
  for (const auto& assignments : invalid)
    EXPECT_THROW(registry.make(optimizer, assignments), std::invalid_argument) << join_names(
        assignments, [](const OptionAssignment& a) { return a.first + "=" + a.second; });
  EXPECT_THROW(registry.make(optimizer, std::vector<OptionAssignment>{{"no_such_key", "1"}}),
               std::invalid_argument);
}

// An optimizer's name as gtest's parameter name: letters and digits, every other character '_'.
inline std::string case_name(std::string name) {
  std::replace_if(
      name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); },
      '_');
  return name;
}

}  // namespace quadtune::testing
