// pso: the clamped velocity update, the absorbing walls and the ring topology.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "quadtune/optimizers/minimize.h"
#include "quadtune/optimizers/population.h"
#include "quadtune/optimizers/pso.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/optimizers/test_functions.h"

namespace quadtune {
namespace {

TEST(Pso, VelocityNeverExceedsTheClampEvenWithHugeAttractions) {
  // A box of widths 2, 10 and 0.5: vmax is half of each.
  const std::vector<double> lower = {-1.0, 0.0, 3.0};
  const std::vector<double> upper = {1.0, 10.0, 3.5};
  std::vector<double> vmax(3);
  for (std::size_t j = 0; j < 3; ++j) vmax[j] = 0.5 * (upper[j] - lower[j]);

  const PsoOptions options;
  Random random(7);
  for (int trial = 0; trial < 200; ++trial) {
    const double sign = trial % 2 == 0 ? 1.0 : -1.0;
    std::vector<double> velocity = {sign * 1e6, -sign * 1e9, sign * 3.0};
    const std::vector<double> x = {0.0, 5.0, 3.2};
    const std::vector<double> p = {sign * 1e12, sign * 1e12, -sign * 1e12};
    const std::vector<double> g = {sign * 1e15, -sign * 1e15, sign * 1e15};
    pso_update_velocity(velocity, x, p, g, vmax, options, random);
    for (std::size_t j = 0; j < 3; ++j) EXPECT_LE(std::abs(velocity[j]), vmax[j]) << j;
  }
}

TEST(Pso, VelocityUpdateIsTheInertiaFormOfConstriction) {
  // With p = g = x only the inertia term remains.
  PsoOptions options;
  const std::vector<double> vmax = {10.0, 10.0};
  const std::vector<double> x = {0.3, -0.2};
  std::vector<double> velocity = {1.0, -2.0};
  Random random(1);
  pso_update_velocity(velocity, x, x, x, vmax, options, random);
  EXPECT_DOUBLE_EQ(velocity[0], 0.7298);
  EXPECT_DOUBLE_EQ(velocity[1], -2.0 * 0.7298);
}

TEST(Pso, ParticleLeavingTheBoxIsClampedAndItsVelocityZeroed) {
  const std::vector<double> lower = {-1.0, -1.0, -1.0};
  const std::vector<double> upper = {1.0, 1.0, 1.0};
  std::vector<double> x = {0.9, -0.9, 0.0};
  std::vector<double> v = {0.5, -0.5, 0.25};
  move_within_box(x, v, lower, upper);
  EXPECT_EQ(x, (std::vector<double>{1.0, -1.0, 0.25}));
  EXPECT_EQ(v, (std::vector<double>{0.0, 0.0, 0.25}));  // the component inside keeps its velocity
}

TEST(Pso, RingTopologyDiffersFromGlobalAndConverges) {
  const OptimizerRegistry registry = builtin_optimizers();
  const Problem sphere = make_test_function("sphere:10");
  const Summary global = minimize(registry.make("pso"), sphere, {3000, 11, {}});
  const Summary ring =
      minimize(registry.make("pso", std::vector<OptionAssignment>{{"topology", "ring"}}), sphere,
               {3000, 11, {}});
  EXPECT_NE(global.history, ring.history);
  EXPECT_EQ(ring.evaluations, 3000u);
  // Far below the best of 3,000 uniform samples (about 17).
  EXPECT_LT(ring.best_f, 1.0);
  EXPECT_LT(global.best_f, 1.0);
}

}  // namespace
}  // namespace quadtune
