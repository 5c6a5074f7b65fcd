// The held-out test (problems/held_out.h, docs/model.md section 10): variants side by side in SIMD
// lanes fly what each variant flies alone; the statistics against a direct computation from
// scalar flights; and `held_out` in the result records of `tune` and `campaign`.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numeric>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "quadtune/campaign/campaign.h"
#include "quadtune/campaign/campaign_config.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/plant/reference_table_cache.h"
#include "quadtune/problems/fitness.h"
#include "quadtune/problems/flight_conditions.h"
#include "quadtune/problems/held_out.h"
#include "quadtune/problems/quadrotor_simulation.h"
#include "quadtune/problems/variant_batch.h"
#include "quadtune/problems/variants.h"
#include "tests/campaign_helpers.h"
#include "tests/cli_runner.h"
#include "tests/flight_checks.h"

namespace quadtune {
namespace {

ModelSettings with(std::initializer_list<std::string> assignments, ModelSettings s = {}) {
  for (const std::string& a : assignments) apply_setting_assignment(s, a);
  EXPECT_EQ(validate(s), "");
  return s;
}

// A variant of docs/model.md section 10's `flight` distribution, its draws given by i.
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

// Lags that the paper's gains do not survive on `step` (docs/model.md section 10: failures come
// with lag).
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
  // Without drag, the wind (which acts through it) goes too.
  EXPECT_FALSE(can_share_lanes(
      flight_variant(0),
      with({"drag=0", "wind_speed=0", "wind_direction=0", "turbulence=none"}, flight_variant(1))));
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

// Refill across variants: 17 variants through the lanes, two diverging (the first at once, so
// that its lane takes the ninth variant mid-flight), one with a longer delay than any before it
// (its commands need more room in flight). Each lane is its variant's flight alone, bit for bit.
TEST(VariantLanes, ARefilledLaneFliesItsNextVariantAsItFliesAlone) {
  std::vector<ModelSettings> variants = {diverging_variant()};
  for (int i = 0; i < 7; ++i) variants.push_back(flight_variant(i));
  variants.push_back(with({"control_delay=0.008"}, flight_variant(7)));
  variants.push_back(diverging_variant());
  for (int i = 8; i < 15; ++i) variants.push_back(flight_variant(i));
  const LoopGains<double> gains = paper_loop_gains();
  const auto table =
      shared_reference_table("step", variants[1].plant.prefilter, variants[1].plant.dt);
  const std::vector<SimulationResult<double>> lanes =
      simulate_variants_batch(variants, *table, gains);
  ASSERT_EQ(lanes.size(), variants.size());
  for (std::size_t i = 0; i < variants.size(); ++i) {
    testing::expect_same_run_bits(lanes[i], simulate_flight(variants[i], *table, gains),
                                  "variant " + std::to_string(i));
  }
  EXPECT_TRUE(lanes[0].diverged);
  EXPECT_TRUE(lanes[9].diverged);
  EXPECT_LT(lanes[0].steps, table->steps() / 2);
}

// The statistics by their definitions (docs/model.md section 10) on a hand-made trajectory: 7
// survivors, so the CVaR is the mean of the worst ceil(1.4) = 2.
TEST(HeldOut, TrajectoryStatisticsByDefinition) {
  std::vector<HeldOutFlight> flights;
  for (double j : {3.0, 7.0, 1.0, 5.0, 2.0, 6.0, 4.0})
    flights.push_back({false, j, j / 10.0, j / 100.0});
  flights.insert(flights.begin() + 2, HeldOutFlight{true, 0.0, 0.0, 0.0});
  flights.push_back(HeldOutFlight{true, 0.0, 0.0, 0.0});
  const TrajectoryStatistics t = trajectory_statistics("helix", flights);
  EXPECT_EQ(t.trajectory, "helix");
  EXPECT_EQ(t.flights, 9u);
  EXPECT_EQ(t.failures, 2u);
  EXPECT_DOUBLE_EQ(t.failure_rate, 2.0 / 9.0);
  EXPECT_DOUBLE_EQ(*t.mean_j, 4.0);
  EXPECT_DOUBLE_EQ(*t.worst_j, 7.0);
  EXPECT_DOUBLE_EQ(*t.cvar_j, 6.5);
  EXPECT_DOUBLE_EQ(*t.mean_effort, 0.4);
  EXPECT_DOUBLE_EQ(*t.mean_saturation, 0.04);
  // One survivor of five: ceil(0.2) = 1.
  const std::vector<HeldOutFlight> one = {{true, 0, 0, 0}, {false, 2.5, 1, 0}, {true, 0, 0, 0}};
  EXPECT_DOUBLE_EQ(*trajectory_statistics("step", one).cvar_j, 2.5);
}

// held_out_test against the same statistics computed directly from each variant's scalar flight,
// on two trajectories, with one variant that diverges on `step`.
TEST(HeldOut, StatisticsFromTheScalarFlights) {
  std::vector<ModelSettings> variants;
  for (int i = 0; i < 6; ++i) variants.push_back(flight_variant(i));
  variants.insert(variants.begin() + 3, diverging_variant());
  const LoopGains<double> gains = paper_loop_gains();
  const std::vector<std::string> trajectories = {"step", "helix"};
  const HeldOut h = held_out_test(variants, gains, trajectories);
  EXPECT_EQ(h.variants, variants.size());
  EXPECT_EQ(h.flights, 2 * variants.size());
  ASSERT_EQ(h.trajectories.size(), 2u);
  std::size_t failures = 0;
  double sum_of_means = 0.0;
  for (std::size_t k = 0; k < trajectories.size(); ++k) {
    const TrajectoryStatistics& t = h.trajectories[k];
    EXPECT_EQ(t.trajectory, trajectories[k]);
    const auto table =
        shared_reference_table(trajectories[k], ModelSettings{}.plant.prefilter, 1e-3);
    std::vector<double> j;
    double effort = 0.0, saturation = 0.0;
    std::size_t failed = 0;
    for (const ModelSettings& v : variants) {
      const SimulationResult<double> run = simulate_flight(v, *table, gains);
      if (run.diverged) {
        ++failed;
        continue;
      }
      j.push_back(plain_j(run));
      effort += run.effort;
      saturation += run.saturation;
    }
    const double n = static_cast<double>(j.size());
    ASSERT_GT(j.size(), 1u);
    EXPECT_EQ(t.flights, variants.size());
    EXPECT_EQ(t.failures, failed);
    EXPECT_EQ(t.failure_rate, static_cast<double>(failed) / static_cast<double>(variants.size()));
    std::sort(j.begin(), j.end());
    const double mean = std::accumulate(j.begin(), j.end(), 0.0) / n;
    const std::size_t tail = static_cast<std::size_t>(std::ceil(0.2 * n));
    const double cvar = std::accumulate(j.end() - static_cast<long>(tail), j.end(), 0.0) /
                        static_cast<double>(tail);
    EXPECT_NEAR(*t.mean_j, mean, 1e-12 * mean);
    EXPECT_NEAR(*t.worst_j, j.back(), 1e-12 * j.back());
    EXPECT_NEAR(*t.cvar_j, cvar, 1e-12 * cvar);
    EXPECT_NEAR(*t.mean_effort, effort / n, 1e-12 * effort / n);
    EXPECT_NEAR(*t.mean_saturation, saturation / n, 1e-12);
    failures += failed;
    sum_of_means += mean;
  }
  EXPECT_GE(h.trajectories[0].failures, 1u);  // the diverging variant
  EXPECT_EQ(h.failures, failures);
  EXPECT_DOUBLE_EQ(h.failure_rate, static_cast<double>(failures) / (2.0 * variants.size()));
  EXPECT_NEAR(*h.mean_j, sum_of_means / 2.0, 1e-12 * sum_of_means);
  EXPECT_GE(h.seconds, 0.0);
}

// With no survivor on a trajectory its five survivor statistics, and the overall mean J, are null.
TEST(HeldOut, NullsWithoutSurvivors) {
  LoopGains<double> gains = paper_loop_gains();
  gains[kLoopPhi].kp = -5.0;  // a negative attitude Kp diverges under any variant
  gains[kLoopTheta].kp = -5.0;
  const std::vector<ModelSettings> variants = {flight_variant(0), flight_variant(1)};
  const nlohmann::ordered_json j = to_json(held_out_test(variants, gains, {"step"}));
  EXPECT_EQ(j["failures"], 2);
  EXPECT_EQ(j["failure_rate"], 1.0);
  EXPECT_TRUE(j["mean_J"].is_null());
  const auto& step = j["trajectories"]["step"];
  EXPECT_EQ(step["flights"], 2);
  for (const char* field : {"mean_J", "worst_J", "cvar_J", "mean_effort", "mean_saturation"})
    EXPECT_TRUE(step[field].is_null()) << field;
}

// The record's held_out without its wall time.
nlohmann::json without_seconds(nlohmann::json held_out) {
  held_out.erase("seconds");
  return held_out;
}

// What held_out_test gives for a record's best gains, the test set applied on top of `base`.
nlohmann::json expected_held_out(const nlohmann::json& record, const ModelSettings& base) {
  const std::vector<double> k = record["best_gains"].get<std::vector<double>>();
  const LoopGains<double> gains = expand_gains(GainLayout::kShared12, std::span<const double>(k));
  return without_seconds(
      nlohmann::json::parse(to_json(held_out_test(base, test_set(), gains)).dump()));
}

// `tune` writes the held_out schema of docs/cli.md, computed from the run's best point on the
// test set on top of the run's own --set settings.
TEST(HeldOut, InTheTuneRecord) {
  const testing::CliRun r = testing::run_quadtune_cli(
      "tune --optimizer random --problem loop:yaw --budget 4 --seed 3 --set prefilter_pole=8 "
      "--json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json record = nlohmann::json::parse(r.out);
  ASSERT_TRUE(record.contains("held_out"));
  const nlohmann::json& h = record["held_out"];
  EXPECT_EQ(h["distribution"], "flight");
  EXPECT_EQ(h["set_seed"], 2);
  EXPECT_EQ(h["variants"], 32);
  EXPECT_EQ(h["flights"], 128);
  EXPECT_TRUE(h["seconds"].is_number());
  std::vector<std::string> names;
  for (const auto& [name, t] : h["trajectories"].items()) {
    names.push_back(name);
    EXPECT_EQ(t["flights"], 32) << name;
    for (const char* field : {"failures", "failure_rate", "mean_J", "worst_J", "cvar_J",
                              "mean_effort", "mean_saturation"})
      EXPECT_TRUE(t.contains(field)) << name << " " << field;
  }
  // Written in the order of the record: ordered_json keeps it, the parser here sorts.
  EXPECT_LT(r.out.find("\"step\":{"), r.out.find("\"figure8\":{"));
  EXPECT_LT(r.out.find("\"helix\":{"), r.out.find("\"square\":{"));
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"figure8", "helix", "square", "step"}));
  ModelSettings base;
  apply_setting_assignment(base, "prefilter_pole=8");
  const nlohmann::json expected = expected_held_out(record, base);
  EXPECT_EQ(without_seconds(h), expected);
  EXPECT_NE(without_seconds(h), expected_held_out(record, ModelSettings{}));
}

// A campaign writes it for the quadrotor problem only, the same at one and two threads (MPI:
// tests/mpi/run_test.cmake).
TEST(HeldOut, InCampaignRecordsAtAnyThreadCount) {
  const OptimizerRegistry& registry = builtin_optimizers();
  const CampaignConfig config = parse_campaign_config(
      R"({"optimizers": [{"name": "random", "options": {"batch_size": 4}}],
          "problems": ["sphere:2", "loop:yaw"], "seeds": 2, "budget": 8, "seed": 5})",
      registry);
  std::vector<std::vector<nlohmann::json>> runs;
  for (std::size_t jobs : {1, 2}) {
    const std::filesystem::path dir = testing::own_folder("held-out-" + std::to_string(jobs));
    std::ostringstream log;
    run_campaign(config, registry, {dir.string(), jobs, false, 0}, log);
    std::vector<nlohmann::json> records;
    std::ifstream in(dir / "results.jsonl");
    for (std::string line; std::getline(in, line);) {
      nlohmann::json record = nlohmann::json::parse(line);
      testing::erase_timings(record);
      if (record["problem"] == "loop:yaw") {
        EXPECT_EQ(record["held_out"]["flights"], 128);
      } else {
        EXPECT_FALSE(record.contains("held_out"));
      }
      records.push_back(record);
    }
    std::sort(records.begin(), records.end(), [](const auto& a, const auto& b) {
      return std::tie(a["problem"], a["seed"]) < std::tie(b["problem"], b["seed"]);
    });
    ASSERT_EQ(records.size(), 4u);
    runs.push_back(records);
    std::filesystem::remove_all(dir);
  }
  EXPECT_EQ(runs[0], runs[1]);
}

}  // namespace
}  // namespace quadtune
