#include "quadtune/optimizers/random_search.h"

#include <vector>

#include "quadtune/optimizers/population.h"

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

Outcome RandomSearch::run(MultiObjectiveContext& context) const {
  const std::size_t n = context.dimension();
  std::vector<double> points(options_.batch_size * n);
  std::vector<double> values(options_.batch_size * context.objective_count());
  while (true) {
    for (std::size_t i = 0; i < options_.batch_size; ++i)
      sample_uniform(context, std::span<double>(points).subspan(i * n, n));
    context.evaluate(PointSet{points, n}, values);
    context.end_generation();
  }
}

}  // namespace quadtune
