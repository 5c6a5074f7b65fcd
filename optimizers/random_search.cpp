#include "optimizers/random_search.h"

#include <vector>

#include "optimizers/population.h"

namespace quadtune {

Outcome RandomSearch::run(Context& context) const {
  const std::size_t n = context.dimension();
  Population batch(options_.batch_size, n);
  while (true) {
    for (std::size_t i = 0; i < batch.size(); ++i) sample_uniform(context, batch.point(i));
    batch.evaluate(context);
    context.end_generation();
  }
}

}  // namespace quadtune
