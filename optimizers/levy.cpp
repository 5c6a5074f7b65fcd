#include "quadtune/optimizers/levy.h"

#include <cmath>
#include <numbers>

namespace quadtune {

bool is_valid_levy_index(double lambda) {
  return lambda > 0.0 && lambda < 2.0;
}

double mantegna_sigma(double lambda) {
  const double numerator = std::tgamma(1.0 + lambda) * std::sin(std::numbers::pi * lambda / 2.0);
  const double denominator =
      std::tgamma((1.0 + lambda) / 2.0) * lambda * std::pow(2.0, (lambda - 1.0) / 2.0);
  return std::pow(numerator / denominator, 1.0 / lambda);
}

double levy_step(Random& random, double lambda, double sigma) {
  const double u = random.normal(0.0, sigma);
  double v = random.normal();
  while (v == 0.0) v = random.normal();
  return u / std::pow(std::abs(v), 1.0 / lambda);
}

}  // namespace quadtune
