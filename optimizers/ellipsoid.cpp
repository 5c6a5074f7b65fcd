#include "quadtune/optimizers/ellipsoid.h"

#include <cmath>
#include <memory>
#include <span>

#include "quadtune/optimizers/random.h"

namespace quadtune {

std::vector<double> ellipsoid_rotation(std::size_t n) {
  Random random(kEllipsoidRotationSeed);
  std::vector<double> r(n * n);
  for (double& v : r) v = random.normal();
  // Modified Gram-Schmidt on the rows.
  for (std::size_t i = 0; i < n; ++i) {
    const std::span<double> row(r.data() + i * n, n);
    for (std::size_t k = 0; k < i; ++k) {
      const std::span<const double> done(r.data() + k * n, n);
      double dot = 0.0;
      for (std::size_t j = 0; j < n; ++j) dot += row[j] * done[j];
      for (std::size_t j = 0; j < n; ++j) row[j] -= dot * done[j];
    }
    double norm = 0.0;
    for (double v : row) norm += v * v;
    norm = std::sqrt(norm);
    for (double& v : row) v /= norm;
  }
  return r;
}

namespace {

struct EllipsoidData {
  std::size_t n;
  std::vector<double> rotation;  // empty: the identity
  std::vector<double> roots;     // sqrt of the axis weights, 10^(3 i / (n - 1))

  // r_i = roots_i (R x)_i.
  void residuals(std::span<const double> x, std::span<double> r) const {
    for (std::size_t i = 0; i < n; ++i) {
      double rx = 0.0;
      if (rotation.empty())
        rx = x[i];
      else
        for (std::size_t j = 0; j < n; ++j) rx += rotation[i * n + j] * x[j];
      r[i] = roots[i] * rx;
    }
  }
  double rotation_at(std::size_t i, std::size_t j) const {
    return rotation.empty() ? (i == j ? 1.0 : 0.0) : rotation[i * n + j];
  }
};

double sum_of_squares(std::span<const double> r) {
  double f = 0.0;
  for (double v : r) f += v * v;
  return f;
}

}  // namespace

void set_ellipsoid(Problem& p, std::size_t n, bool rotated) {
  auto data = std::make_shared<EllipsoidData>();
  data->n = n;
  if (rotated) data->rotation = ellipsoid_rotation(n);
  for (std::size_t i = 0; i < n; ++i)
    data->roots.push_back(
        n == 1 ? 1.0 : std::pow(10.0, 3.0 * static_cast<double>(i) / static_cast<double>(n - 1)));
  p.objective = [data](std::span<const double> x) {
    std::vector<double> r(data->n);
    data->residuals(x, r);
    return sum_of_squares(r);
  };
  // grad f = 2 R^T diag(roots) r.
  p.gradient = [data](std::span<const double> x, std::span<double> g) {
    std::vector<double> r(data->n);
    data->residuals(x, r);
    for (std::size_t j = 0; j < data->n; ++j) {
      g[j] = 0.0;
      for (std::size_t i = 0; i < data->n; ++i)
        g[j] += 2.0 * data->roots[i] * data->rotation_at(i, j) * r[i];
    }
    return sum_of_squares(r);
  };
  p.residual_count = n;
  p.residual_jacobian = [data](std::span<const double> x, std::span<double> r,
                               std::span<double> jacobian, double& f) {
    data->residuals(x, r);
    f = sum_of_squares(r);
    if (!jacobian.empty())
      for (std::size_t i = 0; i < data->n; ++i)
        for (std::size_t j = 0; j < data->n; ++j)
          jacobian[i * data->n + j] = data->roots[i] * data->rotation_at(i, j);
    return true;
  };
  p.residuals = [jacobian = p.residual_jacobian](std::span<const double> x, std::span<double> r,
                                                 double& f) {
    return jacobian(x, r, std::span<double>(), f);
  };
}

}  // namespace quadtune
