#pragma once

// The eigen-decomposition of a small symmetric matrix, A = B diag(values) B^T, by the cyclic
// Jacobi method (G. H. Golub and C. F. Van Loan, "Matrix Computations", 4th ed., section 8.5.3;
// the rotation and the threshold test of Press et al., "Numerical Recipes", 3rd ed., section
// 11.1). CMA-ES needs it for its covariance matrix; Jacobi is accurate for the small eigenvalues of
// an ill-conditioned matrix, deterministic, and at the dimensions tuned here (n <= a few dozen)
// costs microseconds. Only the upper triangle of A is read.

#include <cstddef>
#include <span>

namespace quadtune {

// a: n x n, row-major. values: n eigenvalues, unsorted. vectors: n x n, row-major, eigenvector k
// in column k (vectors[i * n + k]), orthonormal.
void symmetric_eigen(std::span<const double> a, std::size_t n, std::span<double> values,
                     std::span<double> vectors);

}  // namespace quadtune
