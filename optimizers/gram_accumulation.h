#pragma once

// G += J^T J and b += J^T r over `rows` rows of a row-major Jacobian J (n columns) and its
// residuals r: the inner loop of the normal equations (optimizers/residual_normal_equations.h),
// where `ceres` spends most of its own time (40,000 rows a `step` Jacobian). Each entry is summed
// over the rows in their order, one product and one addition a row, so that every n gives the
// same bits; for the quadrotor's n (3, 12, 18) the entries of G's upper triangle stay in
// registers, and the lower triangle is their mirror (a product commutes exactly).

#include <cstddef>

namespace quadtune {

void accumulate_normal_equations(const double* jacobian, const double* r, std::size_t rows,
                                 std::size_t n, double* gram, double* cross);

}  // namespace quadtune
