// Optimizers on the quadrotor: the generic problem adapter, and the claim that on `step`
// at a budget of 1,000 on seed 1, ga and pso beat random search.

#include <gtest/gtest.h>

#include "quadtune/optimizers/minimize.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/problems/problem_registry.h"

namespace quadtune {
namespace {

TEST(QuadrotorProblem, GenericAdapterIsTheSameObjective) {
  auto quadrotor = std::make_shared<const QuadrotorTuningProblem>(make_quadrotor_problem("step"));
  const Problem p = as_generic_problem(quadrotor);
  EXPECT_EQ(p.name, "step");
  EXPECT_EQ(p.dimension(), 12u);
  EXPECT_EQ(p.upper[0], 40.0);
  EXPECT_EQ(p.upper[1], 10.0);
  EXPECT_EQ(p.upper[2], 20.0);
  const std::vector<double> paper = quadrotor->paper_point();
  EXPECT_EQ(p.objective(paper), (*quadrotor)(paper));
  EXPECT_NEAR(p.objective(paper), 0.436295, 0.436295e-4);
  EXPECT_EQ(make_problem("loop:altitude").dimension(), 3u);
  EXPECT_EQ(make_problem("rastrigin:4").dimension(), 4u);
  EXPECT_THROW(make_problem("hover"), std::invalid_argument);
}

TEST(QuadrotorProblem, GaAndPsoBeatRandomSearchOnStep) {
  const Problem step = make_problem("step");
  const OptimizerRegistry registry = builtin_optimizers();
  auto best = [&](const char* name) {
    const Summary s = minimize(registry.make(name), step, {1000, 1, {}});
    EXPECT_EQ(s.evaluations, 1000u) << name;
    return s.best_f;
  };
  const double random = best("random");
  EXPECT_LT(random, 0.436295);  // even random search beats the paper's gains
  EXPECT_LT(best("ga"), random);
  EXPECT_LT(best("pso"), random);
}

}  // namespace
}  // namespace quadtune
