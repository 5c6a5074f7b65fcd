#pragma once

// Multi-objective test functions with known Pareto fronts, as MultiObjectiveProblems with their
// hypervolume reference (E. Zitzler, K. Deb and L. Thiele, "Comparison of multiobjective
// evolutionary algorithms: empirical results", Evolutionary Computation 8(2), 173-195, 2000):
//
//   zdt1:N   f1 = x_1, g = 1 + 9 / (N - 1) sum_{i>=2} x_i, f2 = g (1 - sqrt(f1 / g))
//            on [0, 1]^N (N >= 2); the front is f2 = 1 - sqrt(f1), f1 in [0, 1], where x_i = 0
//            for i >= 2 (convex)
//   zdt2:N   the same with f2 = g (1 - (f1 / g)^2); the front f2 = 1 - f1^2 (concave)
//
// Both have the ideal point (0, 0) and the nadir (1, 1), so their fronts' normalised
// hypervolumes are 2/3 (zdt1) and 1/3 (zdt2).

#include <string>
#include <string_view>
#include <vector>

#include "quadtune/optimizers/multi_objective_problem.h"

namespace quadtune {

// "zdt1", "zdt2".
const std::vector<std::string>& mo_test_function_families();
std::string mo_test_function_description(std::string_view family);

// Whether `name` has the form family:N of a known family (N is not checked).
bool is_mo_test_function_name(std::string_view name);

// The problem "family:N"; throws std::invalid_argument for an unknown family or a dimension that
// is not an integer in [2, 1000].
MultiObjectiveProblem make_mo_test_function(std::string_view name);

// The hypervolume of the family's true front in its reference frame.
double mo_test_function_front_hypervolume(std::string_view family);

}  // namespace quadtune
