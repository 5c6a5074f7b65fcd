#include "quadtune/optimizers/fpa.h"

namespace quadtune {

Fpa::Fpa(const Options& options) : options_(options), sigma_(mantegna_sigma(options.lambda)) {}

void Fpa::propose(Context& context, const Population& flowers, std::size_t best, std::size_t i,
                  std::span<double> candidate) const {
  Random& random = context.random();
  const std::size_t n = flowers.size();
  const std::span<const double> x_best = flowers.point(best);
  if (random.uniform() > options_.switch_probability) {  // eq. 18
    const std::size_t r = random_index_except(random, n, {i});
    add_levy_difference(random, options_.lambda, sigma_, options_.gamma, flowers.point(i), x_best,
                        flowers.point(r), candidate);
  } else {  // eq. 24-25
    const std::size_t p = random_index_except(random, n, {i});
    const std::size_t q = random_index_except(random, n, {i, p});
    const double beta = random.uniform() * (1.0 - options_.flower_constancy);
    add_scaled_difference(x_best, beta, flowers.point(p), flowers.point(q), candidate);
  }
}

Outcome Fpa::run(Context& context) const {
  run_pollination(*this, context, options_.population);
}

}  // namespace quadtune
