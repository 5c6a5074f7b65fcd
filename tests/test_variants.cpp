// The variant sets of docs/model.md section 10: the distribution `flight` as tabled, deterministic
// and disjoint training and test sets, and variants that apply as settings.

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>

#include "quadtune/problems/variants.h"

namespace quadtune {
namespace {

double number(const std::string& text) {
  double v = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  EXPECT_TRUE(error == std::errc() && end == text.data() + text.size()) << text;
  return v;
}

std::map<std::string, std::string> assignments_of(const Variant& v) {
  std::map<std::string, std::string> out;
  for (const auto& [name, value] : v.assignments) EXPECT_TRUE(out.emplace(name, value).second);
  return out;
}

TEST(Variants, SetsHaveTheirSizesSeedsAndIndices) {
  EXPECT_EQ(training_set().variants.size(), 16u);
  EXPECT_EQ(training_set().set_seed, 1u);
  EXPECT_EQ(test_set().variants.size(), 32u);
  EXPECT_EQ(test_set().set_seed, 2u);
  for (const VariantSet* set : {&training_set(), &test_set()}) {
    EXPECT_EQ(set->distribution, "flight");
    for (std::size_t i = 0; i < set->variants.size(); ++i) EXPECT_EQ(set->variants[i].index, i);
  }
}

// Every draw of every variant of both sets in the ranges of docs/model.md section 10's table, the
// fixed settings at their tabled values, and every delay of {0, 2, 4} ms drawn.
TEST(Variants, DrawsLieInTheTabledRanges) {
  const std::map<std::string, std::string> fixed = {
      {"rotor_model", "lagged"},   {"max_rotor_speed", "400"}, {"control_rate", "500"},
      {"noise_position", "0.005"}, {"noise_velocity", "0.01"}, {"noise_angle", "0.001"},
      {"noise_rate", "0.01"},      {"drag", "0.15"},           {"turbulence", "light"}};
  const std::map<std::string, std::pair<double, double>> ranges = {
      {"motor_tau", {0.0125, 0.05}}, {"wind_speed", {0.0, 3.0}},  {"mass_scale", {0.8, 1.2}},
      {"Ixx_scale", {0.8, 1.2}},     {"Iyy_scale", {0.8, 1.2}},   {"Izz_scale", {0.8, 1.2}},
      {"thrust_scale", {0.9, 1.1}},  {"torque_scale", {0.9, 1.1}}};
  std::set<std::string> delays;
  for (const VariantSet* set : {&training_set(), &test_set()})
    for (const Variant& v : set->variants) {
      const auto a = assignments_of(v);
      EXPECT_EQ(a.size(), fixed.size() + ranges.size() + 3);  // delay, direction, seed
      for (const auto& [name, value] : fixed) EXPECT_EQ(a.at(name), value) << name;
      for (const auto& [name, range] : ranges) {
        const double x = number(a.at(name));
        EXPECT_GE(x, range.first) << name;
        EXPECT_LE(x, range.second) << name;
      }
      const double direction = number(a.at("wind_direction"));
      EXPECT_GE(direction, 0.0);
      EXPECT_LT(direction, 2.0 * std::numbers::pi);
      delays.insert(a.at("control_delay"));
      EXPECT_FALSE(a.at("disturbance_seed").empty());
    }
  EXPECT_EQ(delays, (std::set<std::string>{"0", "0.002", "0.004"}));
}

TEST(Variants, DrawsAreDeterministicAndSpread) {
  const VariantSet again = draw_flight_variants(16, 1);
  ASSERT_EQ(again.variants.size(), training_set().variants.size());
  for (std::size_t i = 0; i < again.variants.size(); ++i)
    EXPECT_EQ(again.variants[i].assignments, training_set().variants[i].assignments);
  // A longer set begins with the shorter one: variant i does not depend on N.
  const VariantSet longer = draw_flight_variants(20, 1);
  for (std::size_t i = 0; i < 16; ++i)
    EXPECT_EQ(longer.variants[i].assignments, training_set().variants[i].assignments);
  // The draws are spread over their ranges, not stuck: 48 motor lags cover most of [12.5, 50] ms.
  double low = 1.0, high = 0.0;
  for (const VariantSet* set : {&training_set(), &test_set()})
    for (const Variant& v : set->variants) {
      const double tau = number(assignments_of(v).at("motor_tau"));
      low = std::min(low, tau);
      high = std::max(high, tau);
    }
  EXPECT_LT(low, 0.02);
  EXPECT_GT(high, 0.043);
}

TEST(Variants, TrainingAndTestSetsAreDisjoint) {
  std::set<std::string> seeds;
  for (const VariantSet* set : {&training_set(), &test_set()})
    for (const Variant& v : set->variants)
      EXPECT_TRUE(seeds.insert(assignments_of(v).at("disturbance_seed")).second);
  EXPECT_EQ(seeds.size(), 48u);
}

// Applying a variant sets exactly its values (the text parses back to the drawn double), on top of
// the base settings, which it leaves alone otherwise.
TEST(Variants, ApplyVariantSetsItsValues) {
  ModelSettings base;
  base.pid.tilt_limit = 0.5;
  const Variant& v = training_set().variants[3];
  const ModelSettings s = apply_variant(base, v);
  const auto a = assignments_of(v);
  EXPECT_EQ(s.pid.tilt_limit, 0.5);
  EXPECT_EQ(s.plant.rotor_model, RotorModel::kLagged);
  EXPECT_EQ(s.plant.realism.motor_tau, number(a.at("motor_tau")));
  EXPECT_EQ(s.plant.realism.wind_direction, number(a.at("wind_direction")));
  EXPECT_EQ(s.plant.realism.mass_scale, number(a.at("mass_scale")));
  EXPECT_EQ(std::to_string(s.plant.realism.disturbance_seed), a.at("disturbance_seed"));
  EXPECT_EQ(s.plant.realism.turbulence, Turbulence::kLight);
  EXPECT_EQ(validate(s), "");
  // A base the variant cannot fly with (a control period that is not whole dt steps).
  ModelSettings coarse;
  coarse.plant.dt = 0.003;
  EXPECT_THROW(apply_variant(coarse, v), std::invalid_argument);
}

}  // namespace
}  // namespace quadtune
