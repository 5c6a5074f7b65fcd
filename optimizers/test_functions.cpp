#include "quadtune/optimizers/test_functions.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "quadtune/optimizers/ellipsoid.h"

namespace quadtune {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double sphere(std::span<const double> x) {
  double f = 0.0;
  for (double v : x) f += v * v;
  return f;
}

double rosenbrock(std::span<const double> x) {
  double f = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i];
    const double b = 1.0 - x[i];
    f += 100.0 * a * a + b * b;
  }
  return f;
}

double rastrigin(std::span<const double> x) {
  double f = 10.0 * static_cast<double>(x.size());
  for (double v : x) f += v * v - 10.0 * std::cos(kTwoPi * v);
  return f;
}

double ackley(std::span<const double> x) {
  double squares = 0.0, cosines = 0.0;
  for (double v : x) {
    squares += v * v;
    cosines += std::cos(kTwoPi * v);
  }
  const double n = static_cast<double>(x.size());
  return -20.0 * std::exp(-0.2 * std::sqrt(squares / n)) - std::exp(cosines / n) + 20.0 +
         std::numbers::e;
}

// Gradients, for the derivative-based methods.
double sphere_gradient(std::span<const double> x, std::span<double> g) {
  for (std::size_t i = 0; i < x.size(); ++i) g[i] = 2.0 * x[i];
  return sphere(x);
}

double rosenbrock_gradient(std::span<const double> x, std::span<double> g) {
  std::fill(g.begin(), g.end(), 0.0);
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i];
    g[i] += -400.0 * x[i] * a - 2.0 * (1.0 - x[i]);
    g[i + 1] += 200.0 * a;
  }
  return rosenbrock(x);
}

double rastrigin_gradient(std::span<const double> x, std::span<double> g) {
  for (std::size_t i = 0; i < x.size(); ++i)
    g[i] = 2.0 * x[i] + 10.0 * kTwoPi * std::sin(kTwoPi * x[i]);
  return rastrigin(x);
}

double ackley_gradient(std::span<const double> x, std::span<double> g) {
  double squares = 0.0, cosines = 0.0;
  for (double v : x) {
    squares += v * v;
    cosines += std::cos(kTwoPi * v);
  }
  const double n = static_cast<double>(x.size());
  const double root = std::sqrt(squares / n);
  const double radial = root > 0.0 ? 4.0 * std::exp(-0.2 * root) / (n * root) : 0.0;
  const double wave = std::exp(cosines / n) * kTwoPi / n;
  for (std::size_t i = 0; i < x.size(); ++i) g[i] = radial * x[i] + wave * std::sin(kTwoPi * x[i]);
  return ackley(x);
}

// Residual forms, f = sum r^2, with their Jacobians (row-major, residuals x dimension).
bool sphere_residuals(std::span<const double> x, std::span<double> r, std::span<double> jacobian,
                      double& f) {
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) r[i] = x[i];
  if (!jacobian.empty()) {
    std::fill(jacobian.begin(), jacobian.end(), 0.0);
    for (std::size_t i = 0; i < n; ++i) jacobian[i * n + i] = 1.0;
  }
  f = sphere(x);
  return true;
}

// r_{2i} = 10 (x_{i+1} - x_i^2), r_{2i+1} = 1 - x_i.
bool rosenbrock_residuals(std::span<const double> x, std::span<double> r,
                          std::span<double> jacobian, double& f) {
  const std::size_t n = x.size();
  if (!jacobian.empty()) std::fill(jacobian.begin(), jacobian.end(), 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    r[2 * i] = 10.0 * (x[i + 1] - x[i] * x[i]);
    r[2 * i + 1] = 1.0 - x[i];
    if (jacobian.empty()) continue;
    jacobian[2 * i * n + i] = -20.0 * x[i];
    jacobian[2 * i * n + i + 1] = 10.0;
    jacobian[(2 * i + 1) * n + i] = -1.0;
  }
  f = rosenbrock(x);
  return true;
}

struct Family {
  const char* name;
  const char* description;
  double lower, upper;
  std::size_t min_dimension;
};

const Family kFamilies[] = {
    {"sphere", "sum of squares, [-5.12, 5.12]^N, f* = 0 at 0 (residual form)", -5.12, 5.12, 1},
    {"rosenbrock",
     "Rosenbrock's valley, [-5, 10]^N, f* = 0 at 1, start (-1.2, 1, ...) (residual form)", -5.0,
     10.0, 2},
    {"rastrigin", "Rastrigin, many regular local minima, [-5.12, 5.12]^N, f* = 0 at 0", -5.12, 5.12,
     1},
    {"ackley", "Ackley, a flat outer region and a deep centre, [-32.768, 32.768]^N, f* = 0 at 0",
     -32.768, 32.768, 1},
    {"ellipsoid", "ellipsoid of condition 1e6, separable, [-5, 5]^N, f* = 0 at 0 (residual form)",
     -5.0, 5.0, 1},
    {"ellipsoid_rotated",
     "ellipsoid of condition 1e6 under a fixed random rotation, [-5, 5]^N, f* = 0 at 0 (residual "
     "form)",
     -5.0, 5.0, 1},
};

const Family* find_family(std::string_view name) {
  for (const Family& f : kFamilies)
    if (name == f.name) return &f;
  return nullptr;
}

}  // namespace

const std::vector<std::string>& test_function_families() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (const Family& f : kFamilies) all.emplace_back(f.name);
    return all;
  }();
  return names;
}

std::string test_function_description(std::string_view family) {
  const Family* f = find_family(family);
  return f ? f->description : "";
}

bool is_test_function_name(std::string_view name) {
  const std::size_t colon = name.find(':');
  return colon != std::string_view::npos && find_family(name.substr(0, colon)) != nullptr;
}

Problem make_test_function(std::string_view name) {
  const std::size_t colon = name.find(':');
  const Family* family =
      colon == std::string_view::npos ? nullptr : find_family(name.substr(0, colon));
  if (!family)
    throw std::invalid_argument(
        "unknown test function '" + std::string(name) +
        "' (valid: sphere:N, rosenbrock:N, rastrigin:N, ackley:N, ellipsoid:N, "
        "ellipsoid_rotated:N)");
  const std::string_view digits = name.substr(colon + 1);
  std::size_t n = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() ||
      n < family->min_dimension || n > 1000)
    throw std::invalid_argument("problem " + std::string(name) +
                                ": the dimension must be an integer in [" +
                                std::to_string(family->min_dimension) + ", 1000]");

  Problem p;
  p.name = std::string(name);
  p.lower.assign(n, family->lower);
  p.upper.assign(n, family->upper);
  const std::string_view kind = family->name;
  auto residual_form = [&p](std::size_t count, auto form) {
    p.residual_count = count;
    p.residuals = [form](std::span<const double> x, std::span<double> r, double& f) {
      return form(x, r, std::span<double>(), f);
    };
    p.residual_jacobian = form;
  };
  if (kind == "sphere") {
    p.objective = sphere;
    p.gradient = sphere_gradient;
    residual_form(n, sphere_residuals);
  } else if (kind == "rosenbrock") {
    p.objective = rosenbrock;
    p.gradient = rosenbrock_gradient;
    residual_form(2 * (n - 1), rosenbrock_residuals);
    for (std::size_t i = 0; i < n; ++i) p.start.push_back(i % 2 == 0 ? -1.2 : 1.0);
  } else if (kind == "ellipsoid" || kind == "ellipsoid_rotated") {
    set_ellipsoid(p, n, kind == "ellipsoid_rotated");
  } else if (kind == "rastrigin") {
    p.objective = rastrigin;
    p.gradient = rastrigin_gradient;
  } else {
    p.objective = ackley;
    p.gradient = ackley_gradient;
  }
  return p;
}

}  // namespace quadtune
