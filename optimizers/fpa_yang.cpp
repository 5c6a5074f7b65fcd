#include "quadtune/optimizers/fpa_yang.h"

namespace quadtune {

FpaYang::FpaYang(const Options& options)
    : options_(options), sigma_(mantegna_sigma(options.lambda)) {}

void FpaYang::propose(Context& context, const Population& flowers, std::size_t best, std::size_t i,
                      std::span<double> candidate) const {
  Random& random = context.random();
  const std::span<const double> x_i = flowers.point(i);
  if (random.uniform() < options_.switch_probability) {
    add_levy_difference(random, options_.lambda, sigma_, options_.gamma, x_i, flowers.point(best),
                        x_i, candidate);
  } else {
    const std::size_t j = random.index(flowers.size());
    const std::size_t k = random_index_except(random, flowers.size(), {j});
    const double eps = random.uniform();
    add_scaled_difference(x_i, eps, flowers.point(j), flowers.point(k), candidate);
  }
}

Outcome FpaYang::run(Context& context) const {
  run_pollination(*this, context, options_.population);
}

}  // namespace quadtune
