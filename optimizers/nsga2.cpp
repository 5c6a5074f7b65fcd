#include "quadtune/optimizers/nsga2.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <span>
#include <vector>

#include "quadtune/optimizers/ga_operators.h"
#include "quadtune/optimizers/pareto.h"
#include "quadtune/optimizers/population.h"

namespace quadtune {
namespace {

// Points and their objective vectors, each stored as one block (a generation is one batch).
struct Members {
  Members(std::size_t count, std::size_t dimension, std::size_t objectives)
      : n(dimension), m(objectives), x(count * dimension), f(count * objectives) {}
  std::size_t n, m;
  std::vector<double> x, f;
  std::size_t size() const { return f.size() / m; }
  std::span<double> point(std::size_t i) { return {x.data() + i * n, n}; }
  std::span<const double> point(std::size_t i) const { return {x.data() + i * n, n}; }
  std::span<const double> values(std::size_t i) const { return {f.data() + i * m, m}; }
  void evaluate(MultiObjectiveContext& context) { context.evaluate(PointSet{x, n}, f); }
};

// Each member's non-domination rank (0 for the first front) and crowding distance in its front.
struct Ranking {
  std::vector<std::size_t> rank;
  std::vector<double> crowding;
};

Ranking rank_members(const Members& members) {
  Ranking r{std::vector<std::size_t>(members.size()), std::vector<double>(members.size())};
  const std::vector<std::vector<std::size_t>> fronts = non_dominated_fronts(members.f, members.m);
  for (std::size_t k = 0; k < fronts.size(); ++k) {
    const std::vector<double> d = crowding_distances(members.f, members.m, fronts[k]);
    for (std::size_t i = 0; i < fronts[k].size(); ++i) {
      r.rank[fronts[k][i]] = k;
      r.crowding[fronts[k][i]] = d[i];
    }
  }
  return r;
}

// Deb's crowded-comparison operator: a binary tournament, the first drawn winning a tie.
std::size_t crowded_tournament(Random& random, const Ranking& r) {
  const std::size_t a = random.index(r.rank.size());
  const std::size_t b = random.index(r.rank.size());
  if (r.rank[b] < r.rank[a] || (r.rank[b] == r.rank[a] && r.crowding[b] > r.crowding[a])) return b;
  return a;
}

// The indices of the best `count` of `all` by fronts, the last front cut by decreasing crowding
// distance (ties to the earlier index).
std::vector<std::size_t> select_survivors(const Members& all, std::size_t count) {
  std::vector<std::size_t> survivors;
  for (const std::vector<std::size_t>& front : non_dominated_fronts(all.f, all.m)) {
    if (survivors.size() + front.size() <= count) {
      survivors.insert(survivors.end(), front.begin(), front.end());
      if (survivors.size() == count) break;
      continue;
    }
    const std::vector<double> d = crowding_distances(all.f, all.m, front);
    std::vector<std::size_t> order(front.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return d[a] > d[b]; });
    for (std::size_t k = 0; survivors.size() < count; ++k) survivors.push_back(front[order[k]]);
    break;
  }
  return survivors;
}

}  // namespace

std::string Nsga2Options::validate() const {
  if (population < 4) return "population must be at least 4";
  return variation_error(crossover_probability, crossover_eta, mutation_eta, mutation_rate);
}

Outcome Nsga2::run(MultiObjectiveContext& context) const {
  const std::size_t n = context.dimension();
  const std::size_t m = context.objective_count();
  const std::size_t size = options_.population;
  const std::span<const double> lower = context.lower();
  const std::span<const double> upper = context.upper();
  const Variation variation = variation_of(options_, n);
  Random& random = context.random();

  Members current(size, n, m);
  Members children(size, n, m);
  Members both(2 * size, n, m);
  std::vector<double> spare(n);  // the dropped second child of an odd count

  for (std::size_t i = 0; i < size; ++i) sample_uniform(context, current.point(i));
  current.evaluate(context);
  context.end_generation();
  while (true) {
    const Ranking ranking = rank_members(current);
    for (std::size_t i = 0; i < size; i += 2) {
      const std::span<double> child1 = children.point(i);
      const std::span<double> child2 = i + 1 < size ? children.point(i + 1) : spare;
      const auto parent1 = current.point(crowded_tournament(random, ranking));
      const auto parent2 = current.point(crowded_tournament(random, ranking));
      breed_pair(random, parent1, parent2, lower, upper, variation, child1, child2);
    }
    children.evaluate(context);
    // R = P u Q, then the best N of it.
    std::copy(current.x.begin(), current.x.end(), both.x.begin());
    std::copy(children.x.begin(), children.x.end(), both.x.begin() + static_cast<long>(size * n));
    std::copy(current.f.begin(), current.f.end(), both.f.begin());
    std::copy(children.f.begin(), children.f.end(), both.f.begin() + static_cast<long>(size * m));
    const std::vector<std::size_t> survivors = select_survivors(both, size);
    for (std::size_t k = 0; k < size; ++k) {
      std::ranges::copy(both.point(survivors[k]), current.point(k).begin());
      std::ranges::copy(both.values(survivors[k]), current.f.begin() + static_cast<long>(k * m));
    }
    context.end_generation();
  }
}

}  // namespace quadtune
