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
      // Medians measured at 5,000 evaluations, thresholds about 3x: sphere:10 0.0081 and
      // rosenbrock:5 2.4 (random's: 14 and 181).
      {"ga",
       5000,
       0.025,
       5000,
       7.5,
       {{{"population", "1"}},
        {{"population", "0"}},
        {{"crossover_probability", "-0.1"}},
        {{"crossover_probability", "1.5"}},
        {{"crossover_eta", "0"}},
        {{"crossover_eta", "-1"}},
        {{"mutation_eta", "0"}},
        {{"mutation_rate", "-0.5"}},
        {{"elites", "50"}},
        {{"population", "10"}, {"elites", "12"}},
        {{"tournament_size", "0"}},
        {{"population", "10"}, {"tournament_size", "11"}}}},
  };
  return cases;
}

}  // namespace quadtune::testing
