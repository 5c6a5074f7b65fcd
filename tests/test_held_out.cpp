// The held-out test (problems/held_out.h, MODEL.md section 10): variants side by side in SIMD
// lanes fly what each variant flies alone; the statistics against a direct computation from
// scalar flights; and `held_out` in the result records of `tune` and `campaign`.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "plant/reference_table_cache.h"
#include "problems/fitness.h"
#include "problems/flight_conditions.h"
#include "problems/held_out.h"
#include "problems/quadrotor_simulation.h"
#include "problems/variant_batch.h"

namespace quadtune {
namespace {

ModelSettings with(std::initializer_list<std::string> assignments, ModelSettings s = {}) {
  for (const std::string& a : assignments) apply_setting_assignment(s, a);
  EXPECT_EQ(validate(s), "");
  return s;
}

// A variant of MODEL.md section 10's `flight` distribution, its draws given by i.
ModelSettings flight_variant(int i) {
  const double u = std::fmod(0.618033988749895 * (i + 1), 1.0);  // spread over [0, 1)
  const std::string tau = std::to_string(0.0125 + 0.0375 * u);
  return with(
      {"motor_tau=" + tau, "control_rate=500", "control_delay=" + std::to_string(0.002 * (i % 3)),
       "noise_position=5e-3", "noise_velocity=1e-2", "noise_angle=1e-3", "noise_rate=1e-2",
       "drag=0.15", "wind_speed=" + std::to_string(3.0 * u),
       "wind_direction=" + std::to_string(6 * u), "turbulence=light",
       "mass_scale=" + std::to_string(0.8 + 0.4 * u), "Ixx_scale=" + std::to_string(1.2 - 0.4 * u),
       "Iyy_scale=" + std::to_string(0.9 + 0.2 * u), "Izz_scale=" + std::to_string(1.1 - 0.3 * u),
       "thrust_scale=" + std::to_string(0.9 + 0.2 * u),
       "torque_scale=" + std::to_string(1.1 - 0.2 * u),
       "disturbance_seed=" + std::to_string(100 + i)});
}

// Lags that the paper's gains do not survive on `step` (MODEL.md 10: failures come with lag).
ModelSettings diverging_variant() {
  return with({"motor_tau=0.2", "control_delay=0.004", "mass_scale=1.2"}, flight_variant(0));
}

LoopGains<double> paper_loop_gains() {
  return expand_gains(GainLayout::kShared12, std::span<const double>(kPaperGains));
}

double plain_j(const SimulationResult<double>& run) {
  double j = 0.0;
  for (int loop : kJointFitnessLoops) j += run.rmse[static_cast<std::size_t>(loop)];
  return j;
}

void expect_same_flight(const SimulationResult<double>& lane, const SimulationResult<double>& alone,
                        std::size_t i) {
  ASSERT_EQ(lane.diverged, alone.diverged) << i;
  EXPECT_EQ(lane.steps, alone.steps) << i;
  EXPECT_EQ(lane.failure_time, alone.failure_time) << i;
  ASSERT_EQ(lane.rmse.size(), alone.rmse.size()) << i;
  for (std::size_t k = 0; k < lane.rmse.size(); ++k)
    EXPECT_NEAR(lane.rmse[k], alone.rmse[k], 1e-12 * alone.rmse[k]) << i << " loop " << k;
  EXPECT_NEAR(lane.effort, alone.effort, 1e-12 * alone.effort) << i;
  EXPECT_EQ(lane.saturation, alone.saturation) << i;
}

TEST(VariantLanes, SettingsThatCanShareLanes) {
  EXPECT_TRUE(can_share_lanes(flight_variant(0), flight_variant(1)));
  EXPECT_TRUE(can_share_lanes(flight_variant(2), diverging_variant()));
  EXPECT_FALSE(can_share_lanes(ModelSettings{}, flight_variant(0)));  // lagged or not
  EXPECT_FALSE(can_share_lanes(flight_variant(0), with({"control_rate=250"}, flight_variant(1))));
  EXPECT_FALSE(can_share_lanes(flight_variant(0), with({"noise_position=0", "noise_velocity=0",
                                                        "noise_angle=0", "noise_rate=0"},
                                                       flight_variant(1))));
  EXPECT_FALSE(can_share_lanes(flight_variant(0), with({"drag=0"}, flight_variant(1))));
  EXPECT_FALSE(can_share_lanes(flight_variant(0), with({"mass=0.7"}, flight_variant(1))));
  EXPECT_FALSE(can_share_lanes(flight_variant(0), with({"kp_max=30"}, flight_variant(1))));
}

// A flight's tables are the start of a longer flight's, which held_out_test relies on to share
// one table per variant between its trajectories.
TEST(VariantLanes, ShorterFlightsTablesStartTheLongerOnes) {
  const PlantSettings plant = flight_variant(3).plant;
  const DisturbanceTable short_table = make_disturbance_table(plant, 10000);
  const DisturbanceTable long_table = make_disturbance_table(plant, 80000);
  ASSERT_FALSE(short_table.noise.empty());
  ASSERT_FALSE(short_table.wind.empty());
  EXPECT_TRUE(
      std::equal(short_table.noise.begin(), short_table.noise.end(), long_table.noise.begin()));
  EXPECT_TRUE(
      std::equal(short_table.wind.begin(), short_table.wind.end(), long_table.wind.begin()));
  EXPECT_GT(long_table.noise.size(), short_table.noise.size());
}

// Every lane flies what its variant flies alone: the nominal loop, 11 flight variants (a full
// batch, then a padded one) with every delay of the distribution, and one that diverges; on
// `step` with the tables of `step`, and on `helix` with tables made for `square`.
TEST(VariantLanes, EachLaneIsTheScalarFlightOfItsVariant) {
  std::vector<ModelSettings> variants = {ModelSettings{}};
  for (int i = 0; i < 11; ++i) variants.push_back(flight_variant(i));
  variants.push_back(diverging_variant());
  const LoopGains<double> gains = paper_loop_gains();
  const ModelSettings& base = variants.front();
  for (const auto& [scenario, table_steps] :
       std::vector<std::pair<std::string, long>>{{"step", 0}, {"helix", 80000}}) {
    const auto table = shared_reference_table(scenario, base.plant.prefilter, base.plant.dt);
    const std::vector<SimulationResult<double>> lanes =
        simulate_variants_batch(variants, *table, gains, table_steps);
    ASSERT_EQ(lanes.size(), variants.size());
    int diverged = 0;
    for (std::size_t i = 0; i < variants.size(); ++i) {
      // The flight loop alone (simulate_quadrotor flies the nominal settings on ClosedLoop,
      // which gives the same J but no effort).
      const SimulationResult<double> alone = simulate_flight(variants[i], *table, gains);
      expect_same_flight(lanes[i], alone, i);
      diverged += alone.diverged;
    }
    if (scenario == "step") {
      EXPECT_TRUE(lanes.back().diverged);
    }
    EXPECT_GE(diverged, 1) << scenario;
    EXPECT_LT(diverged, 6) << scenario;
  }
}

}  // namespace
}  // namespace quadtune
