#include "quadtune/optimizers/residual_normal_equations.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "quadtune/optimizers/gram_accumulation.h"
#include "quadtune/optimizers/symmetric_eigen.h"

namespace quadtune {

ResidualNormalEquations::ResidualNormalEquations(std::vector<std::size_t> group_ends, std::size_t n)
    : ends_(std::move(group_ends)), n_(n) {
  if (!std::is_sorted(ends_.begin(), ends_.end()) || n_ == 0)
    throw std::invalid_argument("residual groups must end in order, with columns");
  grams_.assign(ends_.size() * n_ * n_, 0.0);
  crosses_.assign(ends_.size() * n_, 0.0);
  squares_.assign(ends_.size(), 0.0);
}

void ResidualNormalEquations::squares(std::span<const double> r, std::span<double> out) const {
  for (std::size_t g = 0, begin = 0; g < ends_.size(); begin = ends_[g++]) {
    double sum = 0.0;
    for (std::size_t i = begin; i < ends_[g]; ++i) sum += r[i] * r[i];
    out[g] = sum;
  }
}

void ResidualNormalEquations::set(std::span<const double> r, std::span<const double> jacobian) {
  squares(r, squares_);
  std::fill(grams_.begin(), grams_.end(), 0.0);
  std::fill(crosses_.begin(), crosses_.end(), 0.0);
  for (std::size_t g = 0, begin = 0; g < ends_.size(); begin = ends_[g++]) {
    accumulate_normal_equations(jacobian.data() + begin * n_, r.data() + begin, ends_[g] - begin,
                                n_, grams_.data() + g * n_ * n_, crosses_.data() + g * n_);
  }
}

void ResidualNormalEquations::compressed(std::span<const double> scales,
                                         std::span<double> residuals,
                                         std::span<double> jacobian) const {
  std::vector<double> gram(n_ * n_, 0.0), cross(n_, 0.0);
  double c = 0.0;
  for (std::size_t g = 0; g < ends_.size(); ++g) {
    const double w2 = scales[g] * scales[g];
    for (std::size_t j = 0; j < n_ * n_; ++j) gram[j] += w2 * grams_[g * n_ * n_ + j];
    for (std::size_t j = 0; j < n_; ++j) cross[j] += w2 * crosses_[g * n_ + j];
    c += w2 * squares_[g];
  }
  std::vector<double> values(n_), vectors(n_ * n_);
  symmetric_eigen(gram, n_, values, vectors);
  const double largest = *std::max_element(values.begin(), values.end());
  double explained = 0.0;  // ||a||^2
  for (std::size_t k = 0; k < n_; ++k) {
    double* row = jacobian.data() + k * n_;
    if (!(values[k] > 1e-13 * largest)) {
      std::fill(row, row + n_, 0.0);
      residuals[k] = 0.0;
      continue;
    }
    const double root = std::sqrt(values[k]);
    double projection = 0.0;  // (V^T b)_k
    for (std::size_t j = 0; j < n_; ++j) {
      row[j] = root * vectors[j * n_ + k];
      projection += vectors[j * n_ + k] * cross[j];
    }
    residuals[k] = projection / root;
    explained += residuals[k] * residuals[k];
  }
  std::fill(jacobian.begin() + static_cast<std::ptrdiff_t>(n_ * n_), jacobian.end(), 0.0);
  residuals[n_] = std::sqrt(std::max(0.0, c - explained));
}

double scaled_residual_norm(std::span<const double> scales, std::span<const double> squares) {
  double sum = 0.0;
  for (std::size_t g = 0; g < squares.size(); ++g) sum += scales[g] * scales[g] * squares[g];
  return std::sqrt(sum);
}

}  // namespace quadtune
