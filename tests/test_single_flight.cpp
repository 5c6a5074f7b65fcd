// A single flight flown once (`quadtune simulate`, the report's figures, the generalisation
// scores) reads its filtered references from a ReferenceStream (plant/reference_stream.h)
// instead of the shared ReferenceTable: the same values at every RK4 stage, so the same samples
// and the same J, bit for bit, on every scenario, nominal and under the realism settings, for
// flights that survive and flights that diverge. And the plain reference loop that the speed
// of single flights is measured against (benchmarks/plain_loop.h) is the same flight: docs/model.md
// section 8 to 1e-4.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>
#include <vector>

#include "benchmarks/plain_loop.h"
#include "quadtune/plant/reference_stream.h"
#include "quadtune/plant/reference_table.h"
#include "quadtune/plant/reference_table_cache.h"
#include "quadtune/problems/fitness.h"
#include "quadtune/problems/flight_recording.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/problems/quadrotor_simulation.h"
#include "tests/flight_checks.h"

namespace quadtune {
namespace {

bool same_bits(const FilteredReference& a, const FilteredReference& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

ModelSettings with(std::initializer_list<const char*> assignments) {
  ModelSettings s;
  for (const char* a : assignments) apply_setting_assignment(s, a);
  EXPECT_EQ(validate(s), "");
  return s;
}

// The section-8 default, and each of the flight loop's four forms (plant/flight_loop.h): the
// continuous controller with ideal or saturated rotors, a sampled one with noise and model error,
// lagged rotors under wind and turbulence, and everything at once.
std::vector<std::pair<std::string, ModelSettings>> setting_cases() {
  return {{"nominal", ModelSettings{}},
          {"saturated", with({"rotor_model=saturated"})},
          {"sampled", with({"control_rate=250", "control_delay=0.008", "noise_position=1e-2",
                            "noise_angle=2e-3", "mass_scale=0.9", "Izz_scale=1.2"})},
          {"lagged", with({"motor_tau=0.03", "drag=0.2", "wind_speed=4", "wind_direction=1",
                           "turbulence=moderate", "thrust_scale=1.05"})},
          {"everything", with({"motor_tau=0.02", "control_rate=500", "control_delay=0.002",
                               "noise_velocity=1e-2", "noise_rate=1e-2", "drag=0.1",
                               "turbulence=light", "Ixx_scale=1.1", "torque_scale=0.9"})}};
}

// The paper's gains, and the same with Kd_phitheta = 0.3, which diverges a few seconds into
// `step` and just after 40 s on `helix`: many windows into the stream.
std::vector<LoopGains<double>> gain_cases() {
  std::vector<double> fragile(kPaperGains.begin(), kPaperGains.end());
  fragile[8] = 0.3;
  return {expand_gains(GainLayout::kShared12, std::span<const double>(kPaperGains)),
          expand_gains(GainLayout::kShared12, std::span<const double>(fragile))};
}

TEST(ReferenceStream, EveryStageEqualsTheTablesBitForBit) {
  const PrefilterSettings filter;
  // 1 ms: 10,000 steps of `step` end in a partial window (156 x 64 + 16); 3 ms on figure8 too.
  for (const auto& [scenario, dt] :
       std::vector<std::pair<std::string, double>>{{"step", 1e-3},
                                                   {"figure8", 1e-3},
                                                   {"helix", 1e-3},
                                                   {"square", 1e-3},
                                                   {"climb", 1e-3},
                                                   {"figure8", 5e-3}}) {
    const Trajectory trajectory = make_scenario(scenario);
    const ReferenceTable table(trajectory, filter, dt);
    const ReferenceStream stream(trajectory, filter, dt);
    ASSERT_EQ(stream.steps(), table.steps());
    EXPECT_EQ(stream.dt(), table.dt());
    EXPECT_EQ(stream.duration(), table.duration());
    long mismatches = 0;
    for (long n = 0; n < table.steps(); ++n) {
      for (int stage = 0; stage < 4; ++stage)
        mismatches += !same_bits(stream.at(n, stage), table.at(n, stage));
      const RawReference a = stream.raw_at_node(n), b = table.raw_at_node(n);
      mismatches += std::memcmp(&a, &b, sizeof a) != 0;
    }
    mismatches += !same_bits(stream.node(table.steps()), table.node(table.steps()));
    EXPECT_EQ(mismatches, 0) << scenario << " dt " << dt;
  }
}

// Read out of order, a stream integrates again from t = 0 and still gives the table's values.
TEST(ReferenceStream, ReadingBehindTheWindowRestartsAndStaysExact) {
  const Trajectory trajectory = make_scenario("helix");
  const ReferenceTable table(trajectory, {}, 1e-3);
  const ReferenceStream stream(trajectory, {}, 1e-3);
  for (long n : {50000L, 3L, 40000L, 39999L, 64L, 63L, 60000L, 0L, 128L})
    for (int stage = 0; stage < 4 && n < table.steps(); ++stage)
      EXPECT_TRUE(same_bits(stream.at(n, stage), table.at(n, stage))) << n << " " << stage;
  EXPECT_TRUE(same_bits(stream.node(60000), table.node(60000)));
  EXPECT_THROW(ReferenceStream(trajectory, {}, 7e-3), std::invalid_argument);
}

// The J path (simulate_quadrotor: the idealised loop, or the flight loop under realism).
TEST(SingleFlight, SameRunAsTheTablePathOnEveryScenario) {
  for (const auto& [name, settings] : setting_cases())
    for (const std::string& scenario : scenario_names()) {
      const Trajectory trajectory = make_scenario(scenario);
      const ReferenceTable table(trajectory, settings.plant.prefilter, settings.plant.dt);
      for (const LoopGains<double>& gains : gain_cases()) {
        const ReferenceStream stream(trajectory, settings.plant.prefilter, settings.plant.dt);
        testing::expect_same_run_bits(simulate_quadrotor(settings, table, gains),
                                      simulate_quadrotor(settings, stream, gains),
                                      name + " " + scenario);
      }
    }
}

// The recorded path (`quadtune simulate`, the report's figures): every sample, bit for bit.
TEST(SingleFlight, SameSamplesAsTheTablePathOnEveryScenario) {
  for (const auto& [name, settings] : setting_cases()) {
    if (name == "saturated" || name == "everything") continue;  // covered by the J test
    for (const std::string& scenario : scenario_names()) {
      const Trajectory trajectory = make_scenario(scenario);
      const LoopGains<double> gains = gain_cases()[scenario == "helix" ? 1 : 0];
      std::vector<FlightSample> expected;
      const ReferenceTable table(trajectory, settings.plant.prefilter, settings.plant.dt);
      const SimulationResult<double> from_table = simulate_recorded(
          settings, table, gains, [&](const FlightSample& s) { expected.push_back(s); });
      std::size_t count = 0, mismatches = 0;
      const ReferenceStream stream(trajectory, settings.plant.prefilter, settings.plant.dt);
      const SimulationResult<double> from_stream =
          simulate_recorded(settings, stream, gains, [&](const FlightSample& s) {
            if (count < expected.size())
              mismatches += std::memcmp(&s, &expected[count], sizeof s) != 0;
            ++count;
          });
      EXPECT_EQ(count, expected.size()) << name << " " << scenario;
      EXPECT_EQ(mismatches, 0u) << name << " " << scenario;
      testing::expect_same_run_bits(from_table, from_stream, name + " " + scenario);
      EXPECT_EQ(fitness(from_table, kJointFitnessLoops, settings.divergence_penalty,
                        settings.effort_weight),
                fitness(from_stream, kJointFitnessLoops, settings.divergence_penalty,
                        settings.effort_weight));
    }
  }
}

// The generalisation scores fly streams; they are the shared tables' J.
TEST(SingleFlight, GeneralisationIsTheSharedTablesJ) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  std::vector<double> x = problem.paper_point();
  x[8] = 0.3;  // diverges on helix
  const LoopGains<double> gains = problem.loop_gains(x);
  const ModelSettings& s = problem.settings();
  for (const auto& [scenario, j] : generalisation(problem, x)) {
    const auto table = shared_reference_table(scenario, s.plant.prefilter, s.plant.dt);
    EXPECT_EQ(j, fitness(simulate_quadrotor(s, *table, gains), kJointFitnessLoops,
                         s.divergence_penalty, s.effort_weight))
        << scenario;
  }
}

// The plain reference loop flies docs/model.md's model: section 8, and quadtune's own J to 1e-9.
TEST(PlainLoop, ReproducesSectionEight) {
  const std::vector<std::pair<std::string, double>> section8 = {
      {"step", 0.436295}, {"figure8", 0.0412937}, {"helix", 0.108841}, {"square", 0.474891}};
  const ModelSettings settings;
  const LoopGains<double> gains =
      expand_gains(GainLayout::kShared12, std::span<const double>(kPaperGains));
  for (const auto& [name, expected] : section8) {
    plain::Scenario scenario = plain::Scenario::kStep;
    ASSERT_TRUE(plain::scenario_named(name.c_str(), scenario));
    const plain::Result plain = plain::fly(scenario, kPaperGains.data());
    ASSERT_FALSE(plain.diverged) << name;
    EXPECT_NEAR(plain.j, expected, 1e-4 * expected) << name;
    const ReferenceStream stream(make_scenario(name), settings.plant.prefilter, settings.plant.dt);
    const double j = fitness(simulate_quadrotor(settings, stream, gains), kJointFitnessLoops,
                             settings.divergence_penalty, settings.effort_weight);
    EXPECT_NEAR(plain.j, j, 1e-9 * j) << name;
  }
  plain::Scenario unknown = plain::Scenario::kStep;
  EXPECT_FALSE(plain::scenario_named("loop", unknown));
  // A diverged run scores as section 7 says: 1000 + (T - t_f) / T.
  std::array<double, 12> unstable = kPaperGains;
  unstable[6] = -5.0;  // a negative attitude Kp diverges
  const plain::Result diverged = plain::fly(plain::Scenario::kStep, unstable.data());
  EXPECT_TRUE(diverged.diverged);
  EXPECT_GT(diverged.j, 1000.0);
  EXPECT_LT(diverged.j, 1001.0);
}

}  // namespace
}  // namespace quadtune
