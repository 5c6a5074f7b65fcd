#include "quadtune/optimizers/difference_jacobian.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace quadtune {

bool all_finite_values(std::span<const double> values) {
  // Eight sums of their own, so that the loop vectorises without reassociating anything.
  std::array<double, 8> sums{};
  std::size_t i = 0;
  for (; i + sums.size() <= values.size(); i += sums.size())
    for (std::size_t k = 0; k < sums.size(); ++k) sums[k] += values[i + k] - values[i + k];
  for (; i < values.size(); ++i) sums[0] += values[i] - values[i];
  return std::all_of(sums.begin(), sums.end(), [](double s) { return s == 0.0; });
}

DifferenceJacobian::DifferenceJacobian(std::span<const double> lower, std::span<const double> upper,
                                       double relative_step, bool forward,
                                       std::size_t residual_count)
    : lower_(lower.begin(), lower.end()),
      upper_(upper.begin(), upper.end()),
      relative_step_(relative_step),
      forward_(forward),
      n_(lower.size()),
      m_(residual_count),
      columns_(n_),
      stencil_(size() * n_),
      targets_(size()) {
  if (!forward_) second_.resize(m_ * n_);
}

const std::vector<double>& DifferenceJacobian::stencil(std::span<const double> x,
                                                       double* jacobian) {
  const std::size_t per_column = forward_ ? 1 : 2;
  for (std::size_t j = 0; j < n_; ++j) {
    const double xj = x[j];
    const double step =
        std::min(relative_step_ * std::max(1.0, std::abs(xj)), 0.25 * (upper_[j] - lower_[j]));
    Column& c = columns_[j];
    if (forward_) {
      c.h = (xj + (xj + step <= upper_[j] ? step : -step)) - xj;  // into the box
    } else {
      c.central = xj + step <= upper_[j] && xj - step >= lower_[j];
      const double direction = c.central || xj + step <= upper_[j] ? 1.0 : -1.0;
      c.h = (xj + direction * step) - xj;
      c.offset_b = c.central ? -c.h : 2.0 * c.h;
    }
    for (std::size_t k = 0; k < per_column; ++k) {
      double* point = stencil_.data() + (per_column * j + k) * n_;
      std::copy(x.begin(), x.end(), point);
      point[j] = xj + (k == 0 ? c.h : c.offset_b);
      targets_[per_column * j + k] = {(k == 0 ? jacobian : second_.data()) + j, n_};
    }
  }
  return stencil_;
}

bool DifferenceJacobian::finish(std::span<const double> r,
                                std::span<const ResidualOutcome> outcomes,
                                std::span<double> jacobian) {
  const std::size_t per_column = forward_ ? 1 : 2;
  // Which stencil points' residuals are defined: valid, and every value finite (column sums of
  // v - v, row by row).
  std::vector<double> sums_a(n_, 0.0), sums_b(n_, 0.0);
  for (std::size_t i = 0; i < m_; ++i) {
    const double* a = jacobian.data() + i * n_;
    for (std::size_t j = 0; j < n_; ++j) sums_a[j] += a[j] - a[j];
    if (!forward_) {
      const double* b = second_.data() + i * n_;
      for (std::size_t j = 0; j < n_; ++j) sums_b[j] += b[j] - b[j];
    }
  }
  std::vector<char> valid_a(n_), valid_b(n_);
  for (std::size_t j = 0; j < n_; ++j) {
    valid_a[j] = outcomes[per_column * j].valid && sums_a[j] == 0.0;
    valid_b[j] = !forward_ && outcomes[per_column * j + 1].valid && sums_b[j] == 0.0;
  }
  if (forward_) {
    std::vector<double> h(n_);
    for (std::size_t j = 0; j < n_; ++j) h[j] = columns_[j].h;
    for (std::size_t i = 0; i < m_; ++i) {
      double* row = jacobian.data() + i * n_;
      const double ri = r[i];
      for (std::size_t j = 0; j < n_; ++j) row[j] = (row[j] - ri) / h[j];
    }
    for (std::size_t j = 0; j < n_; ++j)  // rare: a diverged stencil point
      if (!valid_a[j])
        for (std::size_t i = 0; i < m_; ++i) jacobian[i * n_ + j] = 0.0;
    return all_finite_values(jacobian);
  }
  for (std::size_t i = 0; i < m_; ++i) {
    double* row = jacobian.data() + i * n_;
    const double* b = second_.data() + i * n_;
    const double ri = r[i];
    for (std::size_t j = 0; j < n_; ++j) {
      const Column& c = columns_[j];
      const double a = row[j], h = c.h;
      double d = 0.0;
      if (c.central && valid_a[j] && valid_b[j])
        d = (a - b[j]) / (2.0 * h);
      else if (!c.central && valid_a[j] && valid_b[j])
        d = (-3.0 * ri + 4.0 * a - b[j]) / (2.0 * h);
      else if (valid_a[j])
        d = (a - ri) / h;
      else if (c.central && valid_b[j])
        d = (ri - b[j]) / h;
      row[j] = d;
    }
  }
  return all_finite_values(jacobian);
}

}  // namespace quadtune
