// lshade (optimizers/lshade.h): the success-history memory, the linear population size reduction
// on the run's budget, and convergence on rosenbrock:10 and the rotated ellipsoid. The standard
// suite (test_optimizer_suite.cpp) runs it too.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "quadtune/optimizers/lshade_memory.h"
#include "quadtune/optimizers/minimize.h"
#include "quadtune/optimizers/observers.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/optimizers/test_functions.h"
#include "tests/run_helpers.h"

namespace quadtune {
namespace {

using quadtune::testing::first_below;
using quadtune::testing::generation_sizes;

Optimizer make(std::vector<OptionAssignment> options = {}) {
  return builtin_optimizers().make("lshade", options);
}

TEST(LshadeMemory, WeightedLehmerMean) {
  // (0.25 * 0.5^2 + 0.75 * 1^2) / (0.25 * 0.5 + 0.75 * 1) = 0.8125 / 0.875.
  EXPECT_DOUBLE_EQ(weighted_lehmer_mean({0.5, 1.0}, {0.25, 0.75}), 0.8125 / 0.875);
  EXPECT_DOUBLE_EQ(weighted_lehmer_mean({0.3}, {1.0}), 0.3);
}

// Entries start at 0.5 and are updated in turn from the improvement-weighted successes; a
// generation without successes changes nothing; CR becomes terminal (drawn as 0) once all
// successful CR were 0, and stays so.
TEST(LshadeMemory, UpdatesOneEntryPerSuccessfulGeneration) {
  SuccessHistory memory(2);
  memory.end_generation();  // no successes
  EXPECT_EQ(memory.f_memory(0), 0.5);
  memory.record_success({0.5, 0.2}, 1.0);
  memory.record_success({1.0, 0.6}, 3.0);
  memory.end_generation();
  EXPECT_DOUBLE_EQ(memory.f_memory(0), 0.8125 / 0.875);
  EXPECT_DOUBLE_EQ(memory.cr_memory(0), (0.25 * 0.04 + 0.75 * 0.36) / (0.25 * 0.2 + 0.75 * 0.6));
  EXPECT_EQ(memory.f_memory(1), 0.5);
  memory.record_success({0.7, 0.0}, 2.0);
  memory.end_generation();
  EXPECT_DOUBLE_EQ(memory.f_memory(1), 0.7);
  EXPECT_LT(memory.cr_memory(1), 0.0);  // terminal
  memory.record_success({0.4, 0.9}, 1.0);
  memory.end_generation();  // entry 0 again
  EXPECT_DOUBLE_EQ(memory.f_memory(0), 0.4);
  EXPECT_DOUBLE_EQ(memory.cr_memory(0), 0.9);
  memory.record_success({0.4, 0.9}, 1.0);
  memory.end_generation();  // entry 1: terminal stays terminal
  EXPECT_LT(memory.cr_memory(1), 0.0);

  // Draws: F in (0, 1], CR in [0, 1], and CR = 0 from the terminal entry.
  Random random(3);
  std::size_t zero_cr = 0;
  for (int i = 0; i < 2000; ++i) {
    const SuccessHistory::Parameters p = memory.draw(random);
    EXPECT_GT(p.f, 0.0);
    EXPECT_LE(p.f, 1.0);
    EXPECT_GE(p.cr, 0.0);
    EXPECT_LE(p.cr, 1.0);
    zero_cr += p.cr == 0.0;
  }
  EXPECT_GT(zero_cr, 800u);  // about half the draws pick entry 1
  EXPECT_LT(zero_cr, 1200u);
}

// The population starts at round(18 D) and after each generation is round(N_init + (N_min -
// N_init) NFE / MAX_NFE) for the evaluations spent so far, MAX_NFE the budget: each generation's
// batch has that size, and the budget is spent to the last evaluation at N_min = 4.
TEST(Lshade, ReducesThePopulationLinearlyOverTheBudget) {
  for (std::size_t budget : {3000u, 10000u}) {
    TraceRecorder trace;
    const Summary s = minimize(make(), make_test_function("sphere:10"), {budget, 1, {&trace}});
    EXPECT_EQ(s.evaluations, budget);
    const std::vector<std::size_t> sizes = generation_sizes(trace);
    ASSERT_GE(sizes.size(), 3u);
    EXPECT_EQ(sizes[0], 180u);
    std::size_t spent = sizes[0], population = 180;
    for (std::size_t g = 1; g + 1 < sizes.size(); ++g) {
      EXPECT_EQ(sizes[g], population) << "budget " << budget << " generation " << g;
      spent += sizes[g];
      const double planned =
          std::round(180.0 + (4.0 - 180.0) * static_cast<double>(spent) / budget);
      population = std::min(population, static_cast<std::size_t>(std::max(planned, 4.0)));
    }
    EXPECT_EQ(population, 4u) << budget;  // the end of the schedule is the end of the budget
    EXPECT_LE(sizes.back(), 4u);
  }
}

// Measured over seeds 1..5 at 50,000 evaluations (5,000 D; the CEC 2014 budget is 10,000 D):
// rosenbrock:10 reaches 1e-10 by 34,460 to 38,562 evaluations and the rotated ellipsoid
// (condition 1e6) 1e-8 by 32,127 to 35,594: current-to-pbest/1 with CR near 1 is invariant to
// rotation. Both are asked for within the budget; with the population shrinking over the whole
// budget, convergence comes in its last third.
TEST(Lshade, SolvesRosenbrockAndTheRotatedEllipsoidAt50000) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Summary rosenbrock =
        minimize(make(), make_test_function("rosenbrock:10"), {50000, seed, {}});
    EXPECT_LT(rosenbrock.best_f, 1e-10) << seed;
    const Summary ellipsoid =
        minimize(make(), make_test_function("ellipsoid_rotated:10"), {50000, seed, {}});
    EXPECT_LT(ellipsoid.best_f, 1e-8) << seed;
    EXPECT_GT(first_below(ellipsoid, 1e-8), 25000u) << seed;  // the schedule is the budget's
  }
}

}  // namespace
}  // namespace quadtune
