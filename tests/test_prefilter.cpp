// The reference prefilter F(s) = K a^5 / (s + a)^5 of docs/model.md section 3, as integrated by the
// shared ReferenceTable (section 5: RK4 at dt = 1 ms).

#include <gtest/gtest.h>

#include <cmath>
#include <span>

#include "quadtune/plant/reference_table.h"
#include "quadtune/problems/fitness.h"
#include "quadtune/problems/model_settings.h"
#include "quadtune/problems/quadrotor_simulation.h"

namespace quadtune {
namespace {

// Step response of a^5 / (s + a)^5: y = 1 - e^{-at} sum_{k<5} (at)^k / k!, and its derivative
// y' = a e^{-at} (at)^4 / 4!.
double step_response(double a, double t) {
  double term = 1.0, sum = 0.0;
  for (int k = 0; k < 5; ++k) {
    sum += term;
    term *= a * t / (k + 1);
  }
  return 1.0 - std::exp(-a * t) * sum;
}
double step_response_rate(double a, double t) {
  return a * std::exp(-a * t) * std::pow(a * t, 4) / 24.0;
}

const RawReference kUnitStep{1.0, 1.0, 1.0, 1.0};

TEST(Prefilter, StartsAtZero) {
  const ReferenceTable table(Trajectory::constant("one", kUnitStep, 1.0), {}, 1e-3);
  for (int c = 0; c < kReferenceChannels; ++c) {
    EXPECT_EQ(table.node(0).value[c], 0.0);
    EXPECT_EQ(table.node(0).rate[c], 0.0);
  }
  EXPECT_EQ(table.raw_at_node(0).z, 1.0);
}

// Unity DC gain [resolved]: the paper's printed 10^-5 would settle at 1e-10.
TEST(Prefilter, UnityDcGain) {
  const ReferenceTable table(Trajectory::constant("one", kUnitStep, 10.0), {}, 1e-3);
  ASSERT_EQ(table.steps(), 10000);
  const FilteredReference& end = table.node(table.steps());
  for (int c = 0; c < kReferenceChannels; ++c) {
    EXPECT_NEAR(end.value[c], 1.0, 1e-12) << "channel " << c;
    EXPECT_NEAR(end.rate[c], 0.0, 1e-12) << "channel " << c;
  }
}

class PrefilterStep : public ::testing::TestWithParam<double> {};

// The filtered value q_5 and its rate q_5' = a (q_4 - q_5) follow the analytic step response.
TEST_P(PrefilterStep, MatchesAnalyticStepResponse) {
  const double pole = GetParam();
  const double dt = 1e-3;
  const PrefilterSettings filter{pole, 1.0};
  const ReferenceTable table(Trajectory::constant("one", kUnitStep, 3.0), filter, dt);
  for (double t : {0.05, 0.1, 0.25, 0.5, 1.0, 2.0, 3.0}) {
    const long n = std::lround(t / dt);
    const FilteredReference& r = table.node(n);
    for (int c = 0; c < kReferenceChannels; ++c) {
      // Measured at a = 10: at most 2e-11 on the value and 5e-10 on the rate.
      EXPECT_NEAR(r.value[c], step_response(pole, t), 1e-9) << "t = " << t << ", channel " << c;
      EXPECT_NEAR(r.rate[c], step_response_rate(pole, t), 1e-8) << "t = " << t << ", channel " << c;
    }
  }
  // Between nodes: the half-step stage references lie between the neighbouring node values.
  for (long n : {50L, 100L, 400L}) {
    const double lo = table.node(n).value[2], hi = table.node(n + 1).value[2];
    const double mid = table.at(n, kStageHalfA).value[2];
    EXPECT_GT(mid, lo);
    EXPECT_LT(mid, hi);
    EXPECT_NEAR(mid, step_response(pole, (static_cast<double>(n) + 0.5) * dt), 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(Poles, PrefilterStep, ::testing::Values(10.0, 4.0));

// The filter is linear, so a DC gain K scales every filtered value and rate. K = 2 is a power of
// two, so the scaling is exact in floating point.
TEST(Prefilter, DcGainScalesTheOutput) {
  ModelSettings settings;
  set_setting(settings, "prefilter_dc_gain", "2");
  ASSERT_EQ(settings.plant.prefilter.dc_gain, 2.0);
  const Trajectory one = Trajectory::constant("one", kUnitStep, 10.0);
  const ReferenceTable unit(one, {}, 1e-3);
  const ReferenceTable doubled(one, settings.plant.prefilter, settings.plant.dt);
  const FilteredReference& end = doubled.node(doubled.steps());
  for (int c = 0; c < kReferenceChannels; ++c) {
    EXPECT_NEAR(end.value[c], 2.0, 2e-12);
    EXPECT_NEAR(end.rate[c], 0.0, 2e-12);
  }
  for (long n : {1L, 10L, 250L, 1000L, 10000L}) {
    for (int c = 0; c < kReferenceChannels; ++c) {
      EXPECT_EQ(doubled.node(n).value[c], 2.0 * unit.node(n).value[c]) << "node " << n;
      EXPECT_EQ(doubled.node(n).rate[c], 2.0 * unit.node(n).rate[c]) << "node " << n;
    }
  }
}

// Each channel is filtered on its own: the table carries x_d, y_d, z_d, psi_d in that order.
TEST(Prefilter, ChannelsAreIndependent) {
  const RawReference raw{1.0, -2.0, 0.5, 0.25};
  const ReferenceTable table(Trajectory::constant("mixed", raw, 1.0), {}, 1e-3);
  const double scale[kReferenceChannels] = {raw.x, raw.y, raw.z, raw.psi};
  for (long n : {100L, 500L}) {
    const double t = static_cast<double>(n) * 1e-3;
    for (int c = 0; c < kReferenceChannels; ++c)
      EXPECT_NEAR(table.node(n).value[c], scale[c] * step_response(10.0, t), 1e-8);
  }
}

// Section 5: the shared table (18 states per step) computes exactly the literal 38-state ODE, in
// which the 20 filter states are integrated along with the loop: the filter never sees the plant,
// and both paths do the same floating-point operations on it, so the results are bit-identical.
TEST(Prefilter, TableMatchesFullOde) {
  const ModelSettings settings;
  const Trajectory step = make_scenario("step");
  const ReferenceTable table(step, settings.plant.prefilter, settings.plant.dt);
  const auto gains = expand_gains(GainLayout::kShared12, std::span<const double>(kPaperGains));
  const auto fast = simulate_quadrotor(settings, table, gains);
  const auto full = simulate_quadrotor_full_ode(settings, step, gains);
  ASSERT_FALSE(fast.diverged);
  ASSERT_FALSE(full.diverged);
  EXPECT_EQ(fast.steps, full.steps);
  for (int i = 0; i < kLoopCount; ++i) EXPECT_EQ(fast.rmse[i], full.rmse[i]) << loop_name(i);
}

}  // namespace
}  // namespace quadtune
