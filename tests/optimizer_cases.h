#pragma once

// Every registered optimizer's entry in the standard suite (tests/test_optimizer_suite.cpp).
// Adding an optimizer takes one entry here: its convergence thresholds on sphere:10 and
// rosenbrock:5 at a stated budget (a median over seeds must fall below them), and option
// assignments that its validation must reject.

#include <cstddef>
#include <string>
#include <vector>

#include "optimizers/registry.h"

namespace quadtune::testing {

struct OptimizerCase {
  std::string name;
  std::size_t sphere_budget;
  double sphere_threshold;  // median best f on sphere:10 over seeds 1..5
  std::size_t rosenbrock_budget;
  double rosenbrock_threshold;  // median best f on rosenbrock:5 over seeds 1..5
  std::vector<std::vector<OptionAssignment>> invalid_options;
};

inline const std::vector<OptimizerCase>& optimizer_cases() {
  static const std::vector<OptimizerCase> cases = {
      // The floor: a uniform sample's expected sphere:10 value is 87, its best of 5,000 about 14.
      {"random", 5000, 25.0, 5000, 1500.0, {{{"batch_size", "0"}}, {{"batch_size", "-3"}}}},
  };
  return cases;
}

}  // namespace quadtune::testing
