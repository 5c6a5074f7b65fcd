#pragma once

// The operators of the real-coded genetic algorithm `ga` (optimizers/genetic_algorithm.h), as free
// functions so that tests can call them directly:
//
//   - sbx_crossover: simulated binary crossover (Deb & Agrawal 1995), in the bounded form of Deb's
//     NSGA-II reference code (Deb, Pratap, Agarwal & Meyarivan 2002), whose spread distribution is
//     truncated at each bound so that both children fall inside the box;
//   - polynomial_mutation: polynomial mutation (Deb & Goyal 1996), in the bounded form of the same
//     code (revision 1.1.6), whose perturbation is scaled by the distance to each bound, so that
//     the mutant falls inside the box;
//   - breed_pair: the two together, as `ga` and `nsga2` breed a pair of children;
//   - tournament_select and keep_elites: selection and elitist replacement.
//
// Both variation operators also clamp their result into the box, only as a guard against rounding;
// mathematically they already stay inside it.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include "quadtune/optimizers/population.h"
#include "quadtune/optimizers/random.h"

namespace quadtune {

namespace detail {

// Parents closer than this in one coordinate are copied, not crossed (EPS in Deb's code).
inline constexpr double kSbxMinimumDistance = 1e-14;

// SBX's spread factor beta_q for a uniform draw u in [0, 1), with the distribution's tail beyond
// spread `beta` (the bound's distance in units of half the parents' distance) cut off.
inline double sbx_spread(double u, double beta, double eta) {
  const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
  const double exponent = 1.0 / (eta + 1.0);
  if (u <= 1.0 / alpha) return std::pow(u * alpha, exponent);
  return std::pow(1.0 / (2.0 - u * alpha), exponent);
}

}  // namespace detail

// Simulated binary crossover of two parents into two children, coordinate by coordinate: with
// probability 0.5 a coordinate is crossed, otherwise (or where the parents coincide) the children
// copy the parents. A crossed coordinate gives children c = m -/+ beta_q (y2 - y1) / 2 about the
// parents' midpoint m, with beta_q drawn from SBX's polynomial distribution of index `eta` (larger
// eta: children nearer their parents) cut at each bound, and handed to the two children in random
// order. The children may alias the parents.
inline void sbx_crossover(Random& random, std::span<const double> parent1,
                          std::span<const double> parent2, std::span<const double> lower,
                          std::span<const double> upper, double eta, std::span<double> child1,
                          std::span<double> child2) {
  for (std::size_t j = 0; j < parent1.size(); ++j) {
    const double x1 = parent1[j];
    const double x2 = parent2[j];
    child1[j] = x1;
    child2[j] = x2;
    if (random.uniform() >= 0.5 || std::abs(x1 - x2) <= detail::kSbxMinimumDistance) continue;
    const double y1 = std::min(x1, x2);
    const double y2 = std::max(x1, x2);
    const double yl = lower[j];
    const double yu = upper[j];
    const double u = random.uniform();
    const double spread_low = detail::sbx_spread(u, 1.0 + 2.0 * (y1 - yl) / (y2 - y1), eta);
    const double spread_high = detail::sbx_spread(u, 1.0 + 2.0 * (yu - y2) / (y2 - y1), eta);
    const double c1 = std::clamp(0.5 * ((y1 + y2) - spread_low * (y2 - y1)), yl, yu);
    const double c2 = std::clamp(0.5 * ((y1 + y2) + spread_high * (y2 - y1)), yl, yu);
    const bool swap = random.uniform() < 0.5;
    child1[j] = swap ? c2 : c1;
    child2[j] = swap ? c1 : c2;
  }
}

// One coordinate y in [lower, upper] moved by polynomial mutation of index `eta` (larger eta:
// smaller steps). The step is delta_q (upper - lower) with delta_q in [-(y - lower), upper - y] /
// (upper - lower), so the result stays in the box.
inline double polynomial_mutate(Random& random, double y, double lower, double upper, double eta) {
  const double width = upper - lower;
  const double exponent = 1.0 / (eta + 1.0);
  const double u = random.uniform();
  double delta;
  if (u < 0.5) {
    const double xy = 1.0 - (y - lower) / width;
    const double value = 2.0 * u + (1.0 - 2.0 * u) * std::pow(xy, eta + 1.0);
    delta = std::pow(value, exponent) - 1.0;
  } else {
    const double xy = 1.0 - (upper - y) / width;
    const double value = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(xy, eta + 1.0);
    delta = 1.0 - std::pow(value, exponent);
  }
  return std::clamp(y + delta * width, lower, upper);
}

// Polynomial mutation of x in place: each coordinate is mutated with probability `probability`.
inline void polynomial_mutation(Random& random, std::span<double> x, std::span<const double> lower,
                                std::span<const double> upper, double eta, double probability) {
  for (std::size_t j = 0; j < x.size(); ++j)
    if (random.uniform() < probability)
      x[j] = polynomial_mutate(random, x[j], lower[j], upper[j], eta);
}

// The variation of `ga` and `nsga2`: SBX with probability crossover_probability per pair, then
// polynomial mutation of each child coordinate by coordinate.
struct Variation {
  double crossover_probability;
  double crossover_eta;
  double mutation_eta;
  double mutation_probability;  // per coordinate
};

// The variation of an optimizer's options (crossover_probability, crossover_eta, mutation_eta and
// mutation_rate, the expected coordinates mutated per child) in dimension n.
template <class Options>
Variation variation_of(const Options& o, std::size_t n) {
  return {o.crossover_probability, o.crossover_eta, o.mutation_eta,
          std::min(1.0, o.mutation_rate / static_cast<double>(n))};
}

// "" when the variation's parameters are usable (given as an optimizer's options: crossover
// probability, the two distribution indices and mutation_rate, the expected coordinates mutated
// per child), else a one-line reason naming the option.
inline std::string variation_error(double crossover_probability, double crossover_eta,
                                   double mutation_eta, double mutation_rate) {
  if (!(crossover_probability >= 0.0 && crossover_probability <= 1.0))
    return "crossover_probability must be in [0, 1]";
  if (!(crossover_eta > 0.0)) return "crossover_eta must be positive";
  if (!(mutation_eta > 0.0)) return "mutation_eta must be positive";
  if (!(mutation_rate >= 0.0)) return "mutation_rate must not be negative";
  return "";
}

// Two children of two parents: crossed by SBX with probability crossover_probability (else
// copies of the parents), then each mutated. The children may not alias the parents.
inline void breed_pair(Random& random, std::span<const double> parent1,
                       std::span<const double> parent2, std::span<const double> lower,
                       std::span<const double> upper, const Variation& variation,
                       std::span<double> child1, std::span<double> child2) {
  if (random.uniform() < variation.crossover_probability) {
    sbx_crossover(random, parent1, parent2, lower, upper, variation.crossover_eta, child1, child2);
  } else {
    std::ranges::copy(parent1, child1.begin());
    std::ranges::copy(parent2, child2.begin());
  }
  for (const std::span<double> child : {child1, child2})
    polynomial_mutation(random, child, lower, upper, variation.mutation_eta,
                        variation.mutation_probability);
}

// Tournament selection with replacement: the best of `size` members drawn uniformly (the first
// drawn wins a tie). Returns its index.
inline std::size_t tournament_select(Random& random, const Population& population,
                                     std::size_t size) {
  std::size_t winner = random.index(population.size());
  for (std::size_t k = 1; k < size; ++k) {
    const std::size_t challenger = random.index(population.size());
    if (population.value(challenger) < population.value(winner)) winner = challenger;
  }
  return winner;
}

// Elitist replacement: `next` becomes the `elites` best members of `parents` (lowest values, ties
// to the lower index), unchanged and with their values, followed by every member of `offspring`.
// Requires elites <= parents.size() and next.size() == elites + offspring.size().
inline void keep_elites(const Population& parents, const Population& offspring, std::size_t elites,
                        Population& next) {
  std::vector<std::size_t> order(parents.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(elites), order.end(),
                    [&](std::size_t a, std::size_t b) {
                      return parents.value(a) < parents.value(b) ||
                             (parents.value(a) == parents.value(b) && a < b);
                    });
  auto copy = [&next](const Population& from, std::size_t i, std::size_t to) {
    std::ranges::copy(from.point(i), next.point(to).begin());
    next.value(to) = from.value(i);
  };
  for (std::size_t k = 0; k < elites; ++k) copy(parents, order[k], k);
  for (std::size_t i = 0; i < offspring.size(); ++i) copy(offspring, i, elites + i);
}

}  // namespace quadtune
