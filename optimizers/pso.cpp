#include "quadtune/optimizers/pso.h"

#include <algorithm>
#include <vector>

#include "quadtune/optimizers/population.h"

namespace quadtune {

std::string PsoOptions::validate() const {
  if (population < 2) return "population must be at least 2";
  if (!(inertia >= 0.0 && inertia < 1.0)) return "inertia must lie in [0, 1)";
  if (c1 < 0.0 || c2 < 0.0) return "c1 and c2 must be non-negative";
  if (topology != "global" && topology != "ring")
    return "topology must be global or ring, got '" + topology + "'";
  if (!(velocity_clamp > 0.0 && velocity_clamp <= 1.0)) return "velocity_clamp must lie in (0, 1]";
  return "";
}

void pso_update_velocity(std::span<double> velocity, std::span<const double> position,
                         std::span<const double> personal_best,
                         std::span<const double> neighbourhood_best,
                         std::span<const double> max_velocity, const PsoOptions& options,
                         Random& random) {
  for (std::size_t j = 0; j < velocity.size(); ++j) {
    const double r1 = random.uniform();
    const double r2 = random.uniform();
    const double v = options.inertia * velocity[j] +
                     options.c1 * r1 * (personal_best[j] - position[j]) +
                     options.c2 * r2 * (neighbourhood_best[j] - position[j]);
    velocity[j] = std::clamp(v, -max_velocity[j], max_velocity[j]);
  }
}

namespace {

// The index of the best personal best in particle i's neighbourhood.
std::size_t neighbourhood_best(const Population& personal_best, std::size_t i, bool ring) {
  if (!ring) return personal_best.best();
  const std::size_t n = personal_best.size();
  std::size_t best = i;
  for (const std::size_t k : {(i + n - 1) % n, (i + 1) % n})
    if (personal_best.value(k) < personal_best.value(best)) best = k;
  return best;
}

}  // namespace

Outcome ParticleSwarm::run(Context& context) const {
  const std::size_t n = context.dimension();
  const std::size_t size = options_.population;
  const bool ring = options_.topology == "ring";

  std::vector<double> max_velocity = box_widths(context);
  for (double& v : max_velocity) v *= options_.velocity_clamp;

  Population swarm(size, n);
  sample_uniform(context, swarm);
  MemberVectors velocity(size, n);
  for (std::size_t i = 0; i < size; ++i)
    for (std::size_t j = 0; j < n; ++j)
      velocity[i][j] = 0.5 * (context.random().uniform(context.lower()[j], context.upper()[j]) -
                              swarm.point(i)[j]);

  swarm.evaluate(context);
  Population personal_best = swarm;
  context.end_generation();

  while (true) {
    for (std::size_t i = 0; i < size; ++i) {
      const std::size_t g = neighbourhood_best(personal_best, i, ring);
      pso_update_velocity(velocity[i], swarm.point(i), personal_best.point(i),
                          personal_best.point(g), max_velocity, options_, context.random());
      move_within_box(swarm.point(i), velocity[i], context.lower(), context.upper());
    }
    swarm.evaluate(context);
    for (std::size_t i = 0; i < size; ++i) {
      if (swarm.value(i) < personal_best.value(i)) {
        std::ranges::copy(swarm.point(i), personal_best.point(i).begin());
        personal_best.value(i) = swarm.value(i);
      }
    }
    context.end_generation();
  }
}

}  // namespace quadtune
