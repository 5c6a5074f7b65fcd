#include "quadtune/optimizers/mo_test_functions.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "quadtune/util/join.h"

namespace quadtune {
namespace {

// ZDT's g = 1 + 9 / (N - 1) sum_{i>=2} x_i.
double zdt_g(std::span<const double> x) {
  double sum = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) sum += x[i];
  return 1.0 + 9.0 / static_cast<double>(x.size() - 1) * sum;
}

}  // namespace

const std::vector<std::string>& mo_test_function_families() {
  static const std::vector<std::string> families = {"zdt1", "zdt2"};
  return families;
}

std::string mo_test_function_description(std::string_view family) {
  if (family == "zdt1")
    return "ZDT1 (Zitzler, Deb & Thiele 2000): a convex front f2 = 1 - sqrt(f1)";
  if (family == "zdt2") return "ZDT2 (Zitzler, Deb & Thiele 2000): a concave front f2 = 1 - f1^2";
  return "";
}

bool is_mo_test_function_name(std::string_view name) {
  const std::size_t colon = name.find(':');
  if (colon == std::string_view::npos) return false;
  const std::string_view family = name.substr(0, colon);
  for (const std::string& f : mo_test_function_families())
    if (f == family) return true;
  return false;
}

double mo_test_function_front_hypervolume(std::string_view family) {
  // The area above the front within the unit box: the integral of sqrt(f1) (zdt1) or f1^2 (zdt2).
  return family == "zdt1" ? 2.0 / 3.0 : 1.0 / 3.0;
}

MultiObjectiveProblem make_mo_test_function(std::string_view name) {
  if (!is_mo_test_function_name(name))
    throw std::invalid_argument("unknown multi-objective test function '" + std::string(name) +
                                "' (valid: " + join_names(mo_test_function_families()) +
                                ", each as family:N)");
  const std::size_t colon = name.find(':');
  const std::string family(name.substr(0, colon));
  const std::string_view digits = name.substr(colon + 1);
  std::size_t n = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() || n < 2 ||
      n > 1000)
    throw std::invalid_argument("problem " + std::string(name) +
                                ": the dimension must be an integer in [2, 1000]");
  MultiObjectiveProblem p;
  p.name = std::string(name);
  p.objective_names = {"f1", "f2"};
  p.lower.assign(n, 0.0);
  p.upper.assign(n, 1.0);
  const bool convex = family == "zdt1";
  p.objective = [convex](std::span<const double> x, std::span<double> f) {
    const double g = zdt_g(x);
    f[0] = x[0];
    f[1] = convex ? g * (1.0 - std::sqrt(x[0] / g)) : g * (1.0 - (x[0] / g) * (x[0] / g));
  };
  p.reference = HypervolumeReference{{0.0, 0.0},
                                     {1.0, 1.0},
                                     "the analytic front of " + family,
                                     mo_test_function_front_hypervolume(family)};
  return p;
}

}  // namespace quadtune
