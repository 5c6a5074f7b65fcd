#pragma once

// A linear least-squares model ||J d + r||^2 kept as the normal equations of its residual groups
// (`ceres` option compress, optimizers/ceres_optimizer.h): for each group g of rows, G_g =
// J_g^T J_g, b_g = J_g^T r_g and c_g = ||r_g||^2. For row scales w_g (IRLS's weights), the n + 1
// rows of compressed() give the same model,
//
//   ||A d + a||^2 = sum_g w_g^2 ||J_g d + r_g||^2 = d^T G d + 2 d^T b + c   for every d,
//
// with G = sum_g w_g^2 G_g (and so b, c): A = Lambda^(1/2) V^T from G = V Lambda V^T, a =
// Lambda^(-1/2) V^T b, and a last row 0 d + sqrt(c - ||a||^2). So a least-squares solver given
// these n + 1 rows instead of the m rows of J takes the same steps up to rounding (the rounding of
// the normal equations rather than of a QR of J), while its own work no longer grows with m: for
// the quadrotor, m = 40,000 rows a flight against n + 1 = 13. Directions whose eigenvalue is below
// 1e-13 of the largest (G is rank-deficient where a gain moves none of a group's errors) are
// left out, with their share of b, which rounding alone puts there.

#include <cstddef>
#include <span>
#include <vector>

namespace quadtune {

class ResidualNormalEquations {
 public:
  // Groups end at group_ends (increasing, the last the row count); n columns.
  ResidualNormalEquations(std::vector<std::size_t> group_ends, std::size_t n);

  std::size_t groups() const { return ends_.size(); }
  std::size_t rows() const { return ends_.empty() ? 0 : ends_.back(); }

  // From the residuals r (rows()) and their Jacobian (rows() x n, row-major).
  void set(std::span<const double> r, std::span<const double> jacobian);
  // c_g of residuals r, group by group (groups() values): what a point without a Jacobian needs.
  void squares(std::span<const double> r, std::span<double> out) const;
  std::span<const double> squares() const { return squares_; }

  // The n + 1 compressed rows for row scales w (groups() values): residuals (n + 1) and their
  // Jacobian ((n + 1) x n, row-major).
  void compressed(std::span<const double> scales, std::span<double> residuals,
                  std::span<double> jacobian) const;

 private:
  std::vector<std::size_t> ends_;
  std::size_t n_;
  std::vector<double> grams_;    // groups x n x n
  std::vector<double> crosses_;  // groups x n
  std::vector<double> squares_;  // groups
};

// sqrt(sum_g w_g^2 c_g): the norm of the scaled residuals whose groups' squares are c.
double scaled_residual_norm(std::span<const double> scales, std::span<const double> squares);

}  // namespace quadtune
