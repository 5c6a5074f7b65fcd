#include "quadtune/optimizers/lshade.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "quadtune/optimizers/lshade_memory.h"
#include "quadtune/optimizers/population.h"

namespace quadtune {

std::string LshadeOptions::validate() const {
  if (!(population_factor > 0.0 && population_factor <= 10000.0))
    return "population_factor must lie in (0, 10000]";
  if (min_population < 4 || min_population > 1000000)
    return "min_population must lie in [4, 1000000]";
  if (memory_size < 1 || memory_size > 1000) return "memory_size must lie in [1, 1000]";
  if (!(archive_rate >= 0.0 && archive_rate <= 100.0)) return "archive_rate must lie in [0, 100]";
  if (!(pbest_rate > 0.0 && pbest_rate <= 1.0)) return "pbest_rate must lie in (0, 1]";
  return "";
}

namespace {

// Member indices by value, best first (ties by index, so that runs are reproducible).
std::vector<std::size_t> ranking(const Population& population) {
  std::vector<std::size_t> order(population.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return population.value(a) < population.value(b);
  });
  return order;
}

// The best `keep` members of `population`, in their order.
Population best_members(const Population& population, std::size_t keep) {
  const std::vector<std::size_t> order = ranking(population);
  std::vector<bool> kept(population.size(), false);
  for (std::size_t r = 0; r < keep; ++r) kept[order[r]] = true;
  Population out(keep, population.dimension());
  for (std::size_t i = 0, k = 0; i < population.size(); ++i) {
    if (!kept[i]) continue;
    std::ranges::copy(population.point(i), out.point(k).begin());
    out.value(k++) = population.value(i);
  }
  return out;
}

// The archive of parents beaten by their trials, one point after another.
class Archive {
 public:
  explicit Archive(std::size_t dimension) : dimension_(dimension) {}
  std::size_t size() const { return points_.size() / dimension_; }
  std::span<const double> point(std::size_t i) const {
    return std::span<const double>(points_).subspan(i * dimension_, dimension_);
  }
  // Adds x, replacing a random member when the archive already holds `capacity`.
  void add(std::span<const double> x, std::size_t capacity, Random& random) {
    if (capacity == 0) return;
    if (size() < capacity) {
      points_.insert(points_.end(), x.begin(), x.end());
    } else {
      const std::size_t i = random.index(size());
      std::ranges::copy(x, points_.begin() + static_cast<std::ptrdiff_t>(i * dimension_));
    }
  }
  // Removes random members until at most `capacity` remain.
  void shrink(std::size_t capacity, Random& random) {
    while (size() > capacity) {
      const std::size_t i = random.index(size()), last = size() - 1;
      std::copy_n(points_.begin() + static_cast<std::ptrdiff_t>(last * dimension_), dimension_,
                  points_.begin() + static_cast<std::ptrdiff_t>(i * dimension_));
      points_.resize(last * dimension_);
    }
  }

 private:
  std::size_t dimension_;
  std::vector<double> points_;
};

}  // namespace

Outcome Lshade::run(Context& context) const {
  const std::size_t n = context.dimension();
  Random& random = context.random();
  const std::span<const double> lower = context.lower(), upper = context.upper();
  const std::size_t initial = std::max(
      options_.min_population,
      static_cast<std::size_t>(std::lround(options_.population_factor * static_cast<double>(n))));
  auto archive_capacity = [&](std::size_t size) {
    return static_cast<std::size_t>(std::lround(options_.archive_rate * static_cast<double>(size)));
  };

  Population population(initial, n);
  sample_uniform(context, population);
  population.evaluate(context);
  context.end_generation();
  SuccessHistory memory(options_.memory_size);
  Archive archive(n);

  while (true) {
    const std::size_t size = population.size();
    const std::vector<std::size_t> order = ranking(population);
    const std::size_t pbest_count = std::min(
        size, std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(
                                           options_.pbest_rate * static_cast<double>(size)))));
    Population trials(size, n);
    std::vector<SuccessHistory::Parameters> parameters(size);
    for (std::size_t i = 0; i < size; ++i) {
      const SuccessHistory::Parameters p = parameters[i] = memory.draw(random);
      const std::span<const double> x = population.point(i);
      const std::span<const double> best = population.point(order[random.index(pbest_count)]);
      std::size_t r1, r2;
      do r1 = random.index(size);
      while (r1 == i);
      do r2 = random.index(size + archive.size());
      while (r2 == i || r2 == r1);
      const std::span<const double> x1 = population.point(r1);
      const std::span<const double> x2 =
          r2 < size ? population.point(r2) : archive.point(r2 - size);
      const std::size_t j_rand = random.index(n);
      const std::span<double> u = trials.point(i);
      for (std::size_t j = 0; j < n; ++j) {
        const bool from_mutant = random.uniform() < p.cr || j == j_rand;
        u[j] = from_mutant ? x[j] + p.f * (best[j] - x[j]) + p.f * (x1[j] - x2[j]) : x[j];
        if (u[j] < lower[j]) u[j] = 0.5 * (lower[j] + x[j]);
        if (u[j] > upper[j]) u[j] = 0.5 * (upper[j] + x[j]);
      }
    }
    trials.evaluate(context);

    for (std::size_t i = 0; i < size; ++i) {
      if (trials.value(i) < population.value(i)) {
        memory.record_success(parameters[i], population.value(i) - trials.value(i));
        archive.add(population.point(i), archive_capacity(size), random);
      }
      if (trials.value(i) <= population.value(i)) {
        std::ranges::copy(trials.point(i), population.point(i).begin());
        population.value(i) = trials.value(i);
      }
    }
    memory.end_generation();

    // Linear population size reduction on the run's own budget.
    const double progress =
        static_cast<double>(context.evaluations()) / static_cast<double>(context.budget());
    const auto planned = static_cast<std::size_t>(std::max(
        0.0,
        std::round(static_cast<double>(initial) +
                   (static_cast<double>(options_.min_population) - static_cast<double>(initial)) *
                       progress)));
    const std::size_t next_size = std::max(planned, std::min(options_.min_population, size));
    if (next_size < size) population = best_members(population, next_size);
    archive.shrink(archive_capacity(population.size()), random);
    context.end_generation();
  }
}

}  // namespace quadtune
