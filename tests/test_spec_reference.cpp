// docs/model.md sections 8 and 11: the paper's gains on every scenario reproduce the reference J_i
// and J, to section 8's relative 1e-4.

#include <gtest/gtest.h>

#include <span>

#include "quadtune/problems/fitness.h"
#include "quadtune/problems/quadrotor_simulation.h"

namespace quadtune {
namespace {

struct ReferenceRow {
  const char* scenario;
  double jx, jy, jz, jpsi, j;
};

const ReferenceRow kRows[] = {
    {"step", 0.240679, 0.171113, 0.0229579, 0.0015444, 0.436295},
    {"figure8", 0.00181846, 0.00418242, 0.0347091, 0.000583729, 0.0412937},
    {"helix", 0.0502894, 0.0204281, 0.0374926, 0.000630499, 0.108841},
    {"square", 0.218331, 0.223547, 0.0324674, 0.000546028, 0.474891},
    // Section 11's training flight, climb(t) = helix(t + 35 s) on 10 s.
    {"climb", 0.1205816899, 0.04601515922, 0.09183767410, 0.001544400902, 0.2599789241},
};

class SpecReference : public ::testing::TestWithParam<ReferenceRow> {};

TEST_P(SpecReference, PaperGainsMatchSectionEight) {
  const ReferenceRow& row = GetParam();
  const ModelSettings settings;
  const ReferenceTable table(make_scenario(row.scenario), settings.plant.prefilter,
                             settings.plant.dt);
  const auto run = simulate_quadrotor(
      settings, table, expand_gains(GainLayout::kShared12, std::span<const double>(kPaperGains)));
  ASSERT_FALSE(run.diverged);
  EXPECT_EQ(run.steps, run.planned_steps);
  constexpr double kRelative = 1e-4;
  EXPECT_NEAR(run.rmse[kLoopX], row.jx, kRelative * row.jx);
  EXPECT_NEAR(run.rmse[kLoopY], row.jy, kRelative * row.jy);
  EXPECT_NEAR(run.rmse[kLoopZ], row.jz, kRelative * row.jz);
  EXPECT_NEAR(run.rmse[kLoopPsi], row.jpsi, kRelative * row.jpsi);
  EXPECT_NEAR(fitness(run, kJointFitnessLoops, settings.divergence_penalty), row.j,
              kRelative * row.j);
}

INSTANTIATE_TEST_SUITE_P(AllScenarios, SpecReference, ::testing::ValuesIn(kRows),
                         [](const auto& info) { return std::string(info.param.scenario); });

}  // namespace
}  // namespace quadtune
