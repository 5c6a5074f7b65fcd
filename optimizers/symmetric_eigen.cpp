#include "quadtune/optimizers/symmetric_eigen.h"

#include <cmath>
#include <vector>

namespace quadtune {

void symmetric_eigen(std::span<const double> a, std::size_t n, std::span<double> values,
                     std::span<double> vectors) {
  // m: a working copy, symmetric from the upper triangle.
  std::vector<double> m(n * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i; j < n; ++j) m[i * n + j] = m[j * n + i] = a[i * n + j];
  for (std::size_t i = 0; i < n * n; ++i) vectors[i] = 0.0;
  for (std::size_t i = 0; i < n; ++i) vectors[i * n + i] = 1.0;

  constexpr int kMaxSweeps = 100;  // convergence is quadratic: a handful of sweeps suffice
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    bool rotated = false;
    for (std::size_t p = 0; p + 1 < n; ++p) {
      for (std::size_t q = p + 1; q < n; ++q) {
        const double apq = m[p * n + q];
        const double app = m[p * n + p], aqq = m[q * n + q];
        // An off-diagonal entry below the rounding of both diagonal entries is zero.
        const double g = 100.0 * std::abs(apq);
        if (std::abs(app) + g == std::abs(app) && std::abs(aqq) + g == std::abs(aqq)) {
          m[p * n + q] = m[q * n + p] = 0.0;
          continue;
        }
        rotated = true;
        // The rotation through phi with cot(2 phi) = theta zeroes m[p][q]; t = tan(phi) is the
        // smaller root of t^2 + 2 theta t - 1 = 0.
        const double theta = (aqq - app) / (2.0 * apq);
        const double t =
            std::abs(theta) > 1e150
                ? 0.5 / theta
                : std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (std::size_t k = 0; k < n; ++k) {  // m <- m J
          const double mkp = m[k * n + p], mkq = m[k * n + q];
          m[k * n + p] = c * mkp - s * mkq;
          m[k * n + q] = s * mkp + c * mkq;
        }
        for (std::size_t k = 0; k < n; ++k) {  // m <- J^T m
          const double mpk = m[p * n + k], mqk = m[q * n + k];
          m[p * n + k] = c * mpk - s * mqk;
          m[q * n + k] = s * mpk + c * mqk;
        }
        m[p * n + q] = m[q * n + p] = 0.0;
        for (std::size_t k = 0; k < n; ++k) {  // vectors <- vectors J
          const double vkp = vectors[k * n + p], vkq = vectors[k * n + q];
          vectors[k * n + p] = c * vkp - s * vkq;
          vectors[k * n + q] = s * vkp + c * vkq;
        }
      }
    }
    if (!rotated) break;
  }
  for (std::size_t i = 0; i < n; ++i) values[i] = m[i * n + i];
}

}  // namespace quadtune
