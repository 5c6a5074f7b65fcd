#pragma once

// Standard test functions as problems: `sphere:N`, `rosenbrock:N`, `rastrigin:N`, `ackley:N`,
// with the usual boxes (Surjanovic & Bingham, Virtual Library of Simulation Experiments), and
// `ellipsoid:N` and `ellipsoid_rotated:N` (optimizers/ellipsoid.h). Every one has its exact
// gradient; sphere, rosenbrock and the ellipsoids also have residual forms with their Jacobians,
// for least-squares methods.
//
//   sphere      sum x_i^2                                   [-5.12, 5.12]^N, f* = 0 at 0
//   rosenbrock  sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2   [-5, 10]^N, f* = 0 at 1,
//               start (-1.2, 1, -1.2, 1, ...)
//   rastrigin   10 N + sum x_i^2 - 10 cos(2 pi x_i)         [-5.12, 5.12]^N, f* = 0 at 0
//   ackley      -20 exp(-0.2 sqrt(mean x_i^2)) - exp(mean cos(2 pi x_i)) + 20 + e
//                                                           [-32.768, 32.768]^N, f* = 0 at 0
//   ellipsoid   sum 10^(6 i / (N - 1)) (R x)_i^2, R = I or a fixed rotation
//                                                           [-5, 5]^N, f* = 0 at 0

#include <string>
#include <string_view>
#include <vector>

#include "quadtune/optimizers/problem.h"

namespace quadtune {

// The names of the families, for listing: "sphere", "rosenbrock", "rastrigin", "ackley",
// "ellipsoid", "ellipsoid_rotated".
const std::vector<std::string>& test_function_families();
std::string test_function_description(std::string_view family);

// Whether `name` has the form family:N of a known family (N is not checked).
bool is_test_function_name(std::string_view name);

// The problem "family:N"; throws std::invalid_argument for an unknown family or a dimension that
// is not an integer in [1, 1000] (rosenbrock: [2, 1000]).
Problem make_test_function(std::string_view name);

}  // namespace quadtune
