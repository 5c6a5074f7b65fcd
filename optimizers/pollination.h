#pragma once

// What `fpa` and `fpa-yang` share (optimizers/fpa.h, optimizers/fpa_yang.h): their options'
// common checks, the draw of random partner flowers, the two kinds of move, and the generation
// loop.
//
// The loop: n flowers drawn uniformly in the box and evaluated as one batch; then, each
// generation, every flower i proposes one candidate (the algorithm's move), the candidate is
// clamped into the box (clamp_to_box, as Yang's reference code's `simplebounds` does), the n
// candidates are evaluated as one batch, and each replaces its flower when it is no worse
// (f_candidate <= f_i, as in Yang's reference code: ties move the flower, so it can drift across
// a plateau). The best flower is therefore always the best point evaluated so far, and it is
// updated once per generation (Yang's code updates it after every single evaluation; a batch of
// n cannot).

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <span>
#include <string>

#include "quadtune/optimizers/levy.h"
#include "quadtune/optimizers/population.h"

namespace quadtune {

// "" when the options shared by the pollination variants are valid, else a one-line reason.
inline std::string validate_pollination_options(std::size_t population, std::size_t min_population,
                                                double switch_probability, double lambda,
                                                double gamma) {
  if (population < min_population)
    return "population must be at least " + std::to_string(min_population);
  if (!(switch_probability >= 0.0 && switch_probability <= 1.0))
    return "switch_probability must be in [0, 1]";
  if (!is_valid_levy_index(lambda)) return "lambda must be in (0, 2)";
  if (!(gamma > 0.0)) return "gamma must be positive";
  return "";
}

// A uniform index in [0, n) that is none of `excluded`, by rejection; some index in [0, n) must
// not be excluded.
inline std::size_t random_index_except(Random& random, std::size_t n,
                                       std::initializer_list<std::size_t> excluded) {
  while (true) {
    const std::size_t k = random.index(n);
    bool taken = false;
    for (std::size_t e : excluded) taken = taken || k == e;
    if (!taken) return k;
  }
}

// out = base + scale (a - b), coordinate by coordinate: both variants' local moves.
inline void add_scaled_difference(std::span<const double> base, double scale,
                                  std::span<const double> a, std::span<const double> b,
                                  std::span<double> out) {
  for (std::size_t j = 0; j < out.size(); ++j) out[j] = base[j] + scale * (a[j] - b[j]);
}

// out = base + gamma L (a - b), with a fresh Lévy step L per coordinate (levy_step with this
// lambda and sigma): both variants' global moves.
inline void add_levy_difference(Random& random, double lambda, double sigma, double gamma,
                                std::span<const double> base, std::span<const double> a,
                                std::span<const double> b, std::span<double> out) {
  for (std::size_t j = 0; j < out.size(); ++j)
    out[j] = base[j] + gamma * levy_step(random, lambda, sigma) * (a[j] - b[j]);
}

// Runs the loop above until the context throws (budget spent or stop requested); never returns.
// `algorithm.propose(context, flowers, best, i, candidate)` writes flower i's candidate, given
// the index of the best flower, drawing its randomness from context.random() only.
template <class Algorithm>
[[noreturn]] void run_pollination(const Algorithm& algorithm, Context& context, std::size_t size) {
  Population flowers(size, context.dimension());
  for (std::size_t i = 0; i < size; ++i) sample_uniform(context, flowers.point(i));
  flowers.evaluate(context);
  context.end_generation();

  Population candidates(size, context.dimension());
  while (true) {
    const std::size_t best = flowers.best();
    for (std::size_t i = 0; i < size; ++i) {
      algorithm.propose(context, static_cast<const Population&>(flowers), best, i,
                        candidates.point(i));
      clamp_to_box(context, candidates.point(i));
    }
    candidates.evaluate(context);
    for (std::size_t i = 0; i < size; ++i) {
      if (!(candidates.value(i) <= flowers.value(i))) continue;
      const std::span<const double> accepted = candidates.point(i);
      std::copy(accepted.begin(), accepted.end(), flowers.point(i).begin());
      flowers.value(i) = candidates.value(i);
    }
    context.end_generation();
  }
}

}  // namespace quadtune
