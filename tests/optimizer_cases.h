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
      // Measured medians over seeds 1-5 at 5,000 evaluations: sphere:10 7.5e-8, rosenbrock:5 0.52
      // (seeds 1-20: 4e-8 and 0.74; about 30% of Rosenbrock runs end between 2.8 and 7.2).
      {"pso",
       5000,
       2e-7,
       5000,
       1.5,
       {{{"population", "1"}},
        {{"population", "0"}},
        {{"inertia", "-0.1"}},
        {{"inertia", "1"}},
        {{"c1", "-1"}},
        {{"c2", "-0.5"}},
        {{"topology", "star"}},
        {{"topology", ""}},
        {{"velocity_clamp", "0"}},
        {{"velocity_clamp", "-0.5"}},
        {{"velocity_clamp", "1.5"}}}},
      // Measured medians over seeds 1-5 at 5,000 evaluations, with the paper's settings: sphere:10
      // 1.6e-4, rosenbrock:5 1.65. The spread is wide: over seeds 1-20, 40% of sphere runs end
      // between 1e-3 and 1 and 25% of Rosenbrock runs between 67 and 121 (within random search's
      // range, 92-635 over seeds 1-5), still improving slowly by the local walk when the budget
      // ends. The medians are 2-3x below the thresholds for these five seeds only; a change that
      // moves one seed from the fast group to the slow one can break them.
      {"bat",
       5000,
       5e-4,
       5000,
       5.0,
       {{{"population", "1"}},
        {{"f_min", "-1"}},
        {{"f_max", "0"}},
        {{"f_min", "3"}},
        {{"f_min", "1"}, {"f_max", "0.5"}},
        {{"alpha", "0"}},
        {{"alpha", "1.5"}},
        {{"gamma", "0"}},
        {{"gamma", "-1"}},
        {{"loudness", "0"}},
        {{"pulse_rate", "-0.1"}},
        {{"pulse_rate", "1.5"}},
        {{"walk_scale", "0"}}}},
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
