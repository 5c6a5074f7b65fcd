#include "quadtune/optimizers/bat.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "quadtune/optimizers/population.h"

namespace quadtune {

std::string BatOptions::validate() const {
  if (population < 2) return "population must be at least 2";
  if (f_min < 0.0) return "f_min must be non-negative";
  if (!(f_max > 0.0)) return "f_max must be positive";
  if (f_min > f_max) return "f_min must not exceed f_max";
  if (!(alpha > 0.0 && alpha <= 1.0)) return "alpha must lie in (0, 1]";
  if (!(gamma > 0.0)) return "gamma must be positive";
  if (!(loudness > 0.0)) return "loudness must be positive";
  if (!(pulse_rate >= 0.0 && pulse_rate <= 1.0)) return "pulse_rate must lie in [0, 1]";
  if (!(walk_scale > 0.0)) return "walk_scale must be positive";
  return "";
}

void bat_update_velocity(std::span<double> velocity, std::span<const double> position,
                         std::span<const double> best, double frequency) {
  // (best - x), not (x - best): see the header.
  for (std::size_t j = 0; j < velocity.size(); ++j)
    velocity[j] += (best[j] - position[j]) * frequency;
}

Outcome BatAlgorithm::run(Context& context) const {
  const std::size_t n = context.dimension();
  const std::size_t size = options_.population;
  const std::vector<double> width = box_widths(context);

  Population bats(size, n);
  sample_uniform(context, bats);
  MemberVectors velocity(size, n);  // bats start at rest
  std::vector<double> loudness(size, options_.loudness);
  std::vector<double> pulse_rate(size, options_.pulse_rate);

  bats.evaluate(context);
  std::vector<double> best(bats.point(bats.best()).begin(), bats.point(bats.best()).end());
  double best_f = bats.value(bats.best());
  context.end_generation();

  Population candidates(size, n);
  for (std::size_t t = 1;; ++t) {
    const double mean_loudness =
        std::accumulate(loudness.begin(), loudness.end(), 0.0) / static_cast<double>(size);
    for (std::size_t i = 0; i < size; ++i) {
      const double frequency =
          options_.f_min + (options_.f_max - options_.f_min) * context.random().uniform();
      bat_update_velocity(velocity[i], bats.point(i), best, frequency);
      const std::span<double> x = candidates.point(i);
      std::ranges::copy(bats.point(i), x.begin());
      move_within_box(x, velocity[i], context.lower(), context.upper());
      if (context.random().uniform() > pulse_rate[i]) {
        for (std::size_t j = 0; j < n; ++j)
          x[j] = best[j] + options_.walk_scale * context.random().uniform(-1.0, 1.0) *
                               mean_loudness * width[j];
        clamp_to_box(context, x);
      }
    }
    candidates.evaluate(context);
    const double rate =
        options_.pulse_rate * (1.0 - std::exp(-options_.gamma * static_cast<double>(t)));
    for (std::size_t i = 0; i < size; ++i) {
      const double f = candidates.value(i);
      if (f < bats.value(i) && context.random().uniform() < loudness[i]) {
        std::ranges::copy(candidates.point(i), bats.point(i).begin());
        bats.value(i) = f;
        loudness[i] *= options_.alpha;
        pulse_rate[i] = rate;
      }
      if (f < best_f) {
        std::ranges::copy(candidates.point(i), best.begin());
        best_f = f;
      }
    }
    context.end_generation();
  }
}

}  // namespace quadtune
