// The genetic algorithm `ga`: its operators (optimizers/ga_operators.h) keep children in the box
// and are centred on their parents, elitism never loses the best member, and a run evaluates each
// generation as one batch. The standard cases are in test_optimizer_suite.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "quadtune/optimizers/ga_operators.h"
#include "quadtune/optimizers/minimize.h"
#include "quadtune/optimizers/observers.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/optimizers/test_functions.h"

namespace quadtune {
namespace {

const std::vector<double> kLower = {-1.0, 0.0, -5.0, 2.0};
const std::vector<double> kUpper = {3.0, 1e-3, 5.0, 40.0};

bool inside(std::span<const double> x) {
  for (std::size_t j = 0; j < x.size(); ++j)
    if (!(x[j] >= kLower[j] && x[j] <= kUpper[j])) return false;
  return true;
}

// A coordinate in the box: uniform, at a bound, or within a hair of one.
double awkward_coordinate(Random& random, std::size_t j) {
  const double width = kUpper[j] - kLower[j];
  switch (random.index(5)) {
    case 0:
      return kLower[j];
    case 1:
      return kUpper[j];
    case 2:
      return kLower[j] + 1e-12 * width * random.uniform();
    case 3:
      return kUpper[j] - 1e-12 * width * random.uniform();
    default:
      return random.uniform(kLower[j], kUpper[j]);
  }
}

struct Moments {
  double mean = 0.0;
  double variance = 0.0;
};

Moments moments(const std::vector<double>& values) {
  Moments m;
  for (double v : values) m.mean += v;
  m.mean /= static_cast<double>(values.size());
  for (double v : values) m.variance += (v - m.mean) * (v - m.mean);
  m.variance /= static_cast<double>(values.size() - 1);
  return m;
}

TEST(GaOperators, SbxKeepsChildrenInsideTheBox) {
  Random random(7);
  std::vector<double> p1(kLower.size()), p2(kLower.size()), c1(kLower.size()), c2(kLower.size());
  for (double eta : {0.1, 2.0, 15.0, 200.0}) {
    for (int draw = 0; draw < 5000; ++draw) {
      for (std::size_t j = 0; j < p1.size(); ++j) {
        p1[j] = awkward_coordinate(random, j);
        p2[j] = awkward_coordinate(random, j);
      }
      sbx_crossover(random, p1, p2, kLower, kUpper, eta, c1, c2);
      ASSERT_TRUE(inside(c1) && inside(c2)) << "eta " << eta << " draw " << draw;
    }
  }
}

TEST(GaOperators, PolynomialMutationKeepsPointsInsideTheBox) {
  Random random(8);
  std::vector<double> x(kLower.size());
  for (double eta : {0.1, 2.0, 20.0, 200.0}) {
    for (int draw = 0; draw < 5000; ++draw) {
      for (std::size_t j = 0; j < x.size(); ++j) x[j] = awkward_coordinate(random, j);
      polynomial_mutation(random, x, kLower, kUpper, eta, 1.0);
      ASSERT_TRUE(inside(x)) << "eta " << eta << " draw " << draw;
    }
  }
}

TEST(GaOperators, SbxChildrenAreCentredOnTheParents) {
  // Away from the bounds: box [-10, 10], parents within [-0.5, 0.7].
  const std::vector<double> lower(3, -10.0), upper(3, 10.0);
  const std::vector<double> p1 = {0.2, -0.5, 0.7}, p2 = {0.6, 0.5, 0.7};
  std::vector<double> c1(3), c2(3);
  std::vector<std::vector<double>> crossed(3);  // the first child, where the coordinate was crossed
  Random random(9);
  const int draws = 40000;
  for (int draw = 0; draw < draws; ++draw) {
    sbx_crossover(random, p1, p2, lower, upper, 15.0, c1, c2);
    for (std::size_t j = 0; j < 3; ++j) {
      // Symmetric about the parents' midpoint, draw by draw.
      ASSERT_NEAR(0.5 * (c1[j] + c2[j]), 0.5 * (p1[j] + p2[j]), 1e-12);
      if (c1[j] != p1[j] || c2[j] != p2[j]) crossed[j].push_back(c1[j]);
    }
  }
  for (std::size_t j = 0; j < 2; ++j) {
    // Half the coordinates are crossed, and a crossed child's mean is the parents' mean.
    EXPECT_NEAR(static_cast<double>(crossed[j].size()) / draws, 0.5, 0.02) << "coordinate " << j;
    const Moments m = moments(crossed[j]);
    const double standard_error = std::sqrt(m.variance / static_cast<double>(crossed[j].size()));
    EXPECT_NEAR(m.mean, 0.5 * (p1[j] + p2[j]), 5.0 * standard_error) << "coordinate " << j;
  }
  // Identical parents give identical children.
  EXPECT_TRUE(crossed[2].empty());
}

TEST(GaOperators, PolynomialMutationIsCentredAndNarrowsAsEtaGrows) {
  Random random(10);
  double previous_spread = std::numeric_limits<double>::infinity();
  for (double eta : {5.0, 20.0, 100.0}) {
    std::vector<double> steps;
    const int draws = 20000;
    for (int draw = 0; draw < draws; ++draw) {
      const double y = random.uniform(-1.0, 1.0);  // away from the bounds of [-10, 10]
      steps.push_back(polynomial_mutate(random, y, -10.0, 10.0, eta) - y);
    }
    const Moments m = moments(steps);
    const double spread = std::sqrt(m.variance);
    EXPECT_NEAR(m.mean, 0.0, 5.0 * spread / std::sqrt(draws)) << "eta " << eta;
    EXPECT_LT(spread, 0.5 * previous_spread) << "eta " << eta;
    previous_spread = spread;
  }
}

TEST(GaOperators, MutationProbabilityIsPerCoordinate) {
  Random random(11);
  std::vector<double> x(kLower.size());
  std::size_t moved = 0, total = 0;
  for (int draw = 0; draw < 5000; ++draw) {
    for (std::size_t j = 0; j < x.size(); ++j) x[j] = 0.5 * (kLower[j] + kUpper[j]);
    const std::vector<double> before = x;
    polynomial_mutation(random, x, kLower, kUpper, 20.0, 0.25);
    for (std::size_t j = 0; j < x.size(); ++j) moved += x[j] != before[j];
    total += x.size();
  }
  EXPECT_NEAR(static_cast<double>(moved) / static_cast<double>(total), 0.25, 0.02);
}

TEST(GaOperators, TournamentPrefersBetterMembers) {
  Population population(4, 1);
  for (std::size_t i = 0; i < 4; ++i) population.value(i) = static_cast<double>(i);
  Random random(12);
  std::vector<int> wins(4, 0);
  const int draws = 20000;
  for (int draw = 0; draw < draws; ++draw) ++wins[tournament_select(random, population, 2)];
  // Binary tournament with replacement: member i (of n, ranked) wins with ((n-i)^2-(n-i-1)^2)/n^2.
  for (std::size_t i = 0; i < 4; ++i) {
    const double k = static_cast<double>(4 - i);
    EXPECT_NEAR(static_cast<double>(wins[i]) / draws, (k * k - (k - 1) * (k - 1)) / 16.0, 0.01);
  }
}

TEST(GaOperators, ElitesSurviveUnchangedAndTheBestNeverWorsens) {
  const std::size_t size = 6, elites = 2, dimension = 3;
  Random random(13);
  Population current(size, dimension), next(size, dimension), children(size - elites, dimension);
  auto fill = [&](Population& p, double worst) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (double& x : p.point(i)) x = random.uniform();
      p.value(i) = random.uniform(0.0, worst);
    }
  };
  fill(current, 10.0);
  for (int generation = 0; generation < 200; ++generation) {
    fill(children, 20.0);  // children mostly worse than their parents
    const std::size_t best = current.best();
    const std::vector<double> best_point(current.point(best).begin(), current.point(best).end());
    const double best_value = current.value(best);
    std::vector<double> sorted;
    for (std::size_t i = 0; i < size; ++i) sorted.push_back(current.value(i));
    std::sort(sorted.begin(), sorted.end());
    keep_elites(current, children, elites, next);
    EXPECT_EQ(next.value(0), best_value);
    EXPECT_EQ(std::vector<double>(next.point(0).begin(), next.point(0).end()), best_point);
    EXPECT_EQ(next.value(1), sorted[1]);
    for (std::size_t i = 0; i < children.size(); ++i)
      EXPECT_EQ(next.value(elites + i), children.value(i));
    EXPECT_LE(next.value(next.best()), best_value);
    std::swap(current, next);
  }
}

TEST(GeneticAlgorithm, EvaluatesEachGenerationAsOneBatchAndKeepsItsBest) {
  Problem problem = make_test_function("rastrigin:4");
  std::vector<std::size_t> batches;
  const auto objective = problem.objective;
  problem.batch_objective = [&](const PointSet& points, std::span<double> values) {
    batches.push_back(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) values[i] = objective(points[i]);
  };
  const std::vector<OptionAssignment> options = {{"population", "20"}, {"elites", "3"}};
  const Optimizer ga = builtin_optimizers().make("ga", options);
  TraceRecorder trace;
  const Summary s = minimize(ga, problem, {20 + 17 * 10, 4, {&trace}});

  // The first population, then 17 children per generation, each batch followed by the end of a
  // generation; the twelfth batch finds no budget left and is not evaluated.
  ASSERT_EQ(batches.size(), 11u);
  EXPECT_EQ(batches.front(), 20u);
  for (std::size_t i = 1; i < batches.size(); ++i) EXPECT_EQ(batches[i], 17u);
  EXPECT_EQ(s.evaluations, 190u);
  ASSERT_EQ(trace.generations().size(), 11u);
  for (std::size_t g = 1; g < trace.generations().size(); ++g) {
    EXPECT_EQ(trace.generations()[g].evaluations, 20u + 17u * g);
    EXPECT_LE(trace.generations()[g].best_f, trace.generations()[g - 1].best_f);
  }
  // It improves on its first population.
  double first_best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 20; ++i) first_best = std::min(first_best, trace.values()[i]);
  EXPECT_LT(s.best_f, first_best);
}

}  // namespace
}  // namespace quadtune
