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
      // The seed paper's FPA, as printed, is weak: its frequent global move takes 1% Lévy steps.
      // Measured median over seeds 1..5 (over seeds 1..30 in brackets): sphere:10 at 10,000
      // evaluations 3.97 (4.48; random 12.9); rosenbrock:5 at 50,000 5.43 (4.2, with a fifth of
      // the runs stalled above 14; random 98). Thresholds about 2.5x and 3x those. At 5,000
      // evaluations its rosenbrock:5 median, 160 (180), is not clearly better than random's
      // (291), and its upper quartile is worse (649 against 531), so that budget shows nothing.
      {"fpa",
       10000,
       10.0,
       50000,
       15.0,
       {{{"population", "0"}},
        {{"population", "1"}},
        {{"population", "2"}},
        {{"switch_probability", "-0.1"}},
        {{"switch_probability", "1.5"}},
        {{"lambda", "0"}},
        {{"lambda", "-1"}},
        {{"lambda", "2"}},
        {{"lambda", "2.5"}},
        {{"gamma", "0"}},
        {{"gamma", "-0.01"}},
        {{"flower_constancy", "-0.5"}},
        {{"flower_constancy", "1.5"}}}},
      // Yang's FPA. Measured median over seeds 1..5 (over seeds 1..30 in brackets): sphere:10 at
      // 5,000 evaluations 0.88 (0.84, worst 2.8; random 13.8); rosenbrock:5 at 10,000 1.23 (0.66,
      // worst 3.1; random 256). Thresholds about 3x those.
      {"fpa-yang",
       5000,
       2.5,
       10000,
       4.0,
       {{{"population", "0"}},
        {{"population", "1"}},
        {{"switch_probability", "-0.1"}},
        {{"switch_probability", "1.01"}},
        {{"lambda", "0"}},
        {{"lambda", "2"}},
        {{"lambda", "3"}},
        {{"gamma", "0"}},
        {{"gamma", "-1"}}}},
  };
  return cases;
}

}  // namespace quadtune::testing
