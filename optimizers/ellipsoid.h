#pragma once

// The ellipsoid test functions, `ellipsoid:N` and `ellipsoid_rotated:N`, with condition number
// 1e6 (the "ellipsoid" of N. Hansen and A. Ostermeier, Evolutionary Computation 9(2), 2001, and
// f_10 of the BBOB suite, without its offset and oscillation):
//
//   f(x) = sum_i 10^(6 i / (N - 1)) (R x)_i^2,  i = 0 .. N-1,   [-5, 5]^N, f* = 0 at 0,
//
// with R = I for `ellipsoid` and, for `ellipsoid_rotated`, a fixed orthogonal matrix: the
// Gram-Schmidt orthonormalisation of the rows of an N x N standard normal matrix drawn from a
// generator seeded with kEllipsoidRotationSeed, so the problem is the same in every run. The
// rotated one is not separable: a search that adapts only per-coordinate scales cannot follow it.
// Both have their exact gradient and a residual form r_i = 10^(3 i / (N - 1)) (R x)_i, with its
// Jacobian.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "quadtune/optimizers/problem.h"

namespace quadtune {

inline constexpr std::uint64_t kEllipsoidRotationSeed = 20010602;

// The rotation of `ellipsoid_rotated:N`, row-major N x N.
std::vector<double> ellipsoid_rotation(std::size_t n);

// Sets p's objective, gradient and residual form (p's box is set by the caller).
void set_ellipsoid(Problem& p, std::size_t n, bool rotated);

}  // namespace quadtune
