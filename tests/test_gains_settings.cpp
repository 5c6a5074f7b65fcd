// Gain layouts and parsing (docs/model.md section 4), the model settings, and the named problems of
// section 7.

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/controllers/gains.h"
#include "quadtune/plant/reference_table.h"
#include "quadtune/problems/fitness.h"
#include "quadtune/problems/model_settings.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/problems/quadrotor_simulation.h"
#include "quadtune/problems/variants.h"

namespace quadtune {
namespace {

// The message of the std::invalid_argument that `f` throws; fails the test if it throws none.
template <class F>
std::string invalid_argument_message(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument thrown";
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// --- parse_gains -------------------------------------------------------------------------------

TEST(ParseGains, PaperKeyword) {
  const std::vector<double> k = parse_gains("paper", GainLayout::kShared12);
  EXPECT_EQ(k, std::vector<double>(kPaperGains.begin(), kPaperGains.end()));
  EXPECT_EQ(parse_gains("paper", GainLayout::kIndependent18),
            paper_gains(GainLayout::kIndependent18));
}

TEST(ParseGains, TwelveNumbers) {
  const std::vector<double> k =
      parse_gains("1, 2.5,-3,4e-1,5,6,7,8,9,10,11,0.125", GainLayout::kShared12);
  EXPECT_EQ(k, (std::vector<double>{1, 2.5, -3, 0.4, 5, 6, 7, 8, 9, 10, 11, 0.125}));
  // The paper's numbers written out parse to the paper's gains.
  EXPECT_EQ(parse_gains("22.14,1.27,10.82,24.53,1.01,12.49,7,0.2,2.16,5.06,6.07,0.8",
                        GainLayout::kShared12),
            std::vector<double>(kPaperGains.begin(), kPaperGains.end()));
  std::string eighteen;
  for (int i = 1; i <= 18; ++i) {
    if (i > 1) eighteen.push_back(',');
    eighteen.append(std::to_string(i));
  }
  EXPECT_EQ(parse_gains(eighteen, GainLayout::kIndependent18).size(), 18u);
}

TEST(ParseGains, RejectsBadInput) {
  using L = GainLayout;
  std::string m = invalid_argument_message([] { parse_gains("1,2,3", L::kShared12); });
  EXPECT_TRUE(contains(m, "12")) << m;
  EXPECT_TRUE(contains(m, "got 3")) << m;
  m = invalid_argument_message(
      [] { parse_gains("1,2,3,4,5,6,7,8,9,10,11,12", L::kIndependent18); });
  EXPECT_TRUE(contains(m, "18")) << m;
  m = invalid_argument_message([] { parse_gains("1,2,3,4,5,6,7,8,9,10,11,12,13", L::kShared12); });
  EXPECT_TRUE(contains(m, "got 13")) << m;
  m = invalid_argument_message([] { parse_gains("1,2,x,4,5,6,7,8,9,10,11,12", L::kShared12); });
  EXPECT_TRUE(contains(m, "gain 3")) << m;
  EXPECT_TRUE(contains(m, "not a number")) << m;
  EXPECT_TRUE(contains(m, "'x'")) << m;
  m = invalid_argument_message([] { parse_gains("1,2,3,4,5,6,7,8,9,10,11,nan", L::kShared12); });
  EXPECT_TRUE(contains(m, "gain 12")) << m;
  EXPECT_TRUE(contains(m, "finite")) << m;
  m = invalid_argument_message([] { parse_gains("inf,2,3,4,5,6,7,8,9,10,11,12", L::kShared12); });
  EXPECT_TRUE(contains(m, "gain 1")) << m;
  EXPECT_TRUE(contains(m, "finite")) << m;
  m = invalid_argument_message([] { parse_gains("nan", L::kShared12); });
  EXPECT_TRUE(contains(m, "finite")) << m;
  m = invalid_argument_message([] { parse_gains("inf", L::kShared12); });
  EXPECT_TRUE(contains(m, "finite")) << m;
  // Empty items, trailing garbage and an empty string are not numbers.
  for (const char* text : {"", "1,,3,4,5,6,7,8,9,10,11,12", "1,2,3,4,5,6,7,8,9,10,11,12,",
                           "1,2,3,4,5,6,7,8,9,10,11,12abc", "Paper"}) {
    m = invalid_argument_message([&] { parse_gains(text, L::kShared12); });
    EXPECT_FALSE(m.empty()) << "'" << text << "'";
  }
}

// --- layouts -----------------------------------------------------------------------------------

std::vector<double> iota_gains(int n) {
  std::vector<double> k;
  for (int i = 0; i < n; ++i) k.push_back(i + 1.0);
  return k;
}

void expect_triple(const PidGains<double>& g, double kp, double ki, double kd, const char* loop) {
  EXPECT_EQ(g.kp, kp) << loop;
  EXPECT_EQ(g.ki, ki) << loop;
  EXPECT_EQ(g.kd, kd) << loop;
}

// Section 4: the shared layout gives x and y one triple, phi and theta another.
TEST(GainLayouts, SharedExpansion) {
  const std::vector<double> k = iota_gains(12);
  const LoopGains<double> g = expand_gains(GainLayout::kShared12, std::span<const double>(k));
  expect_triple(g[kLoopX], 1, 2, 3, "x");
  expect_triple(g[kLoopY], 1, 2, 3, "y");
  expect_triple(g[kLoopZ], 4, 5, 6, "z");
  expect_triple(g[kLoopPhi], 7, 8, 9, "phi");
  expect_triple(g[kLoopTheta], 7, 8, 9, "theta");
  expect_triple(g[kLoopPsi], 10, 11, 12, "psi");
}

TEST(GainLayouts, IndependentExpansion) {
  const std::vector<double> k = iota_gains(18);
  const LoopGains<double> g = expand_gains(GainLayout::kIndependent18, std::span<const double>(k));
  for (int loop = 0; loop < kLoopCount; ++loop)
    expect_triple(g[loop], 3 * loop + 1, 3 * loop + 2, 3 * loop + 3, loop_name(loop));
}

TEST(GainLayouts, PaperGainsAgreeAcrossLayouts) {
  const std::vector<double> k18 = paper_gains(GainLayout::kIndependent18);
  ASSERT_EQ(k18.size(), 18u);
  const LoopGains<double> a =
      expand_gains(GainLayout::kShared12, std::span<const double>(kPaperGains));
  const LoopGains<double> b =
      expand_gains(GainLayout::kIndependent18, std::span<const double>(k18));
  for (int loop = 0; loop < kLoopCount; ++loop)
    expect_triple(b[loop], a[loop].kp, a[loop].ki, a[loop].kd, loop_name(loop));
  expect_triple(a[kLoopZ], 24.53, 1.01, 12.49, "z");  // docs/model.md section 8
  EXPECT_EQ(paper_gains(GainLayout::kShared12),
            std::vector<double>(kPaperGains.begin(), kPaperGains.end()));
}

TEST(GainLayouts, NamesAndBounds) {
  const std::vector<std::string> shared = gain_names(GainLayout::kShared12);
  const std::vector<std::string> independent = gain_names(GainLayout::kIndependent18);
  ASSERT_EQ(shared.size(), 12u);
  ASSERT_EQ(independent.size(), 18u);
  EXPECT_EQ(shared[0], "Kp_xy");
  EXPECT_EQ(shared[4], "Ki_z");
  EXPECT_EQ(shared[8], "Kd_phitheta");
  EXPECT_EQ(shared[11], "Kd_psi");
  EXPECT_EQ(independent[3 * kLoopTheta + 2], "Kd_theta");
  EXPECT_EQ(independent[3 * kLoopY], "Kp_y");
  EXPECT_EQ(gain_count(GainLayout::kShared12), 12);
  EXPECT_EQ(gain_count(GainLayout::kIndependent18), 18);
  // Section 7: Kp in [0, 40], Ki in [0, 10], Kd in [0, 20] for every loop.
  const std::vector<double> upper = gain_upper_bounds(GainLayout::kIndependent18);
  ASSERT_EQ(upper.size(), 18u);
  for (std::size_t i = 0; i < upper.size(); i += 3) {
    EXPECT_EQ(upper[i], 40.0);
    EXPECT_EQ(upper[i + 1], 10.0);
    EXPECT_EQ(upper[i + 2], 20.0);
  }
}

// --- model settings ----------------------------------------------------------------------------

TEST(ModelSettingsTest, DefaultsAreMODELmd) {
  const ModelSettings s;
  EXPECT_EQ(validate(s), "");
  const nlohmann::json j = to_json(s);
  EXPECT_EQ(j.at("mass"), 0.65);
  EXPECT_EQ(j.at("Ixx"), 7.5e-3);
  EXPECT_EQ(j.at("Izz"), 1.3e-2);
  EXPECT_EQ(j.at("Jr"), 6e-5);
  EXPECT_EQ(j.at("thrust_factor"), 3.5e-5);
  EXPECT_EQ(j.at("drag_factor"), 7.5e-7);
  EXPECT_EQ(j.at("max_rotor_speed"), 400.0);
  EXPECT_EQ(j.at("dt"), 1e-3);
  EXPECT_EQ(j.at("divergence_angle"), 1.5);
  EXPECT_EQ(j.at("tilt_limit"), std::numbers::pi / 4);
  EXPECT_EQ(j.at("prefilter_pole"), 10.0);
  EXPECT_EQ(j.at("prefilter_dc_gain"), 1.0);
  EXPECT_EQ(j.at("rotor_model"), "ideal");
  EXPECT_EQ(j.at("gravity_compensation"), true);
  EXPECT_EQ(j.at("divergence_penalty"), 1e3);
  EXPECT_EQ(j.size(), setting_infos().size());
}

TEST(ModelSettingsTest, SetSettingChangesJson) {
  ModelSettings s;
  const nlohmann::json before = to_json(s);
  set_setting(s, "mass", "0.7");
  EXPECT_EQ(s.plant.parameters.mass, 0.7);
  nlohmann::json after = to_json(s);
  EXPECT_NE(after, before);
  EXPECT_EQ(after.at("mass"), 0.7);
  after["mass"] = 0.65;
  EXPECT_EQ(after, before);  // nothing else changed

  set_setting(s, "rotor_model", "saturated");
  EXPECT_EQ(s.plant.rotor_model, RotorModel::kSaturated);
  EXPECT_EQ(to_json(s).at("rotor_model"), "saturated");
  set_setting(s, "gravity_compensation", "off");
  EXPECT_FALSE(s.pid.gravity_compensation);
  set_setting(s, "gravity_compensation", "true");
  EXPECT_TRUE(s.pid.gravity_compensation);
  // Every listed setting is settable by its name, with the value it already has.
  for (const SettingInfo& info : setting_infos()) {
    ModelSettings t;
    const nlohmann::json all = to_json(t);
    const nlohmann::json& value = all.at(info.name);
    const std::string text = value.is_string()    ? value.get<std::string>()
                             : value.is_boolean() ? (value.get<bool>() ? "true" : "false")
                                                  : value.dump();
    EXPECT_NO_THROW(set_setting(t, info.name, text)) << info.name << " = " << text;
    EXPECT_EQ(to_json(t), to_json(ModelSettings{})) << info.name;
  }
}

TEST(ModelSettingsTest, RejectsBadSettings) {
  ModelSettings s;
  const nlohmann::json before = to_json(s);
  std::string m = invalid_argument_message([&] { set_setting(s, "mas", "0.7"); });
  EXPECT_TRUE(contains(m, "unknown setting 'mas'")) << m;
  EXPECT_TRUE(contains(m, "mass")) << m;  // lists the valid names
  m = invalid_argument_message([&] { set_setting(s, "mass", "heavy"); });
  EXPECT_TRUE(contains(m, "not a number")) << m;
  m = invalid_argument_message([&] { set_setting(s, "mass", "0.7kg"); });
  EXPECT_TRUE(contains(m, "not a number")) << m;
  m = invalid_argument_message([&] { set_setting(s, "mass", "nan"); });
  EXPECT_TRUE(contains(m, "finite")) << m;
  m = invalid_argument_message([&] { set_setting(s, "mass", "0"); });
  EXPECT_TRUE(contains(m, "mass")) << m;
  m = invalid_argument_message([&] { set_setting(s, "mass", "-1"); });
  EXPECT_TRUE(contains(m, "mass must be a number in (0, 10000]")) << m;
  m = invalid_argument_message([&] { set_setting(s, "gravity", "1e300"); });
  EXPECT_TRUE(contains(m, "gravity must be a number in (0, 100]")) << m;
  m = invalid_argument_message([&] { set_setting(s, "dt", "0"); });
  EXPECT_TRUE(contains(m, "dt")) << m;
  m = invalid_argument_message([&] { set_setting(s, "dt", "-0.001"); });
  EXPECT_TRUE(contains(m, "dt")) << m;
  m = invalid_argument_message([&] { set_setting(s, "tilt_limit", "1.5707963267948966"); });
  EXPECT_TRUE(contains(m, "tilt_limit")) << m;
  m = invalid_argument_message([&] { set_setting(s, "tilt_limit", "2"); });
  EXPECT_TRUE(contains(m, "tilt_limit")) << m;
  m = invalid_argument_message([&] { set_setting(s, "tilt_limit", "0"); });
  EXPECT_TRUE(contains(m, "tilt_limit")) << m;
  m = invalid_argument_message([&] { set_setting(s, "Jr", "-1e-5"); });
  EXPECT_TRUE(contains(m, "Jr")) << m;
  m = invalid_argument_message([&] { set_setting(s, "rotor_model", "magic"); });
  EXPECT_TRUE(contains(m, "rotor_model")) << m;
  m = invalid_argument_message([&] { set_setting(s, "gravity_compensation", "maybe"); });
  EXPECT_TRUE(contains(m, "gravity_compensation")) << m;
  // A rejected value leaves the settings as they were.
  EXPECT_EQ(to_json(s), before);
  // Jr = 0 (no gyroscopic effect) and a tilt limit just under pi/2 are allowed.
  EXPECT_NO_THROW(set_setting(s, "Jr", "0"));
  EXPECT_NO_THROW(set_setting(s, "tilt_limit", "1.57"));
}

TEST(ModelSettingsTest, Assignments) {
  ModelSettings s;
  apply_setting_assignment(s, "dt=0.002");
  EXPECT_EQ(s.plant.dt, 0.002);
  apply_setting_assignment(s, "rotor_model=saturated");
  EXPECT_EQ(s.plant.rotor_model, RotorModel::kSaturated);
  std::string m = invalid_argument_message([&] { apply_setting_assignment(s, "dt"); });
  EXPECT_TRUE(contains(m, "name=value")) << m;
  m = invalid_argument_message([&] { apply_setting_assignment(s, "=0.002"); });
  EXPECT_TRUE(contains(m, "name=value")) << m;
  m = invalid_argument_message([&] { apply_setting_assignment(s, "dt="); });
  EXPECT_TRUE(contains(m, "not a number")) << m;
  EXPECT_EQ(s.plant.dt, 0.002);
}

// A dt that does not divide T is refused when the problem is built.
TEST(ModelSettingsTest, DtMustDivideTheScenario) {
  ModelSettings s;
  set_setting(s, "dt", "0.003");
  const std::string m = invalid_argument_message([&] { make_quadrotor_problem("step", s); });
  EXPECT_TRUE(contains(m, "does not divide")) << m;
  set_setting(s, "dt", "0.002");
  EXPECT_EQ(make_quadrotor_problem("step", s).simulate(kPaperGains).planned_steps, 5000);
}

// Every number setting has a range: a value far beyond any vehicle (1e13) is refused, naming the
// setting, its interval and the value; and every variant of the training and test sets
// (docs/model.md section 10) lies inside every range.
TEST(ModelSettingsTest, EveryNumberSettingHasARange) {
  const nlohmann::json defaults = to_json(ModelSettings{});
  int numbers = 0;
  for (const SettingInfo& info : setting_infos()) {
    const nlohmann::json& value = defaults.at(info.name);
    if (!value.is_number_float()) continue;  // choices, flags and the seed
    ++numbers;
    for (const char* text : {"1e13", "-1e13"}) {
      ModelSettings s;
      const std::string m = invalid_argument_message([&] { set_setting(s, info.name, text); });
      EXPECT_TRUE(contains(m, "setting " + info.name + " must")) << info.name << ": " << m;
      EXPECT_TRUE(contains(m, " in [") || contains(m, " in (")) << m;
      EXPECT_TRUE(contains(m, std::string("got ") + (text[0] == '-' ? "-1e+13" : "1e+13"))) << m;
    }
  }
  EXPECT_GE(numbers, 35);
  for (const VariantSet* set : {&training_set(), &test_set()})
    for (const Variant& v : set->variants)
      EXPECT_NO_THROW(apply_variant(ModelSettings{}, v)) << v.index;
}

// The number at one end of a range as docs/cli.md writes it: "0.1", "10^12", "pi/2", "-2 pi".
double range_end(std::string text) {
  double sign = 1.0;
  if (text.rfind("-", 0) == 0) {
    sign = -1.0;
    text.erase(0, 1);
  }
  if (text == "pi") return sign * std::numbers::pi;
  if (text == "pi/2") return sign * std::numbers::pi / 2;
  if (text == "2 pi") return sign * 2 * std::numbers::pi;
  if (const std::size_t power = text.find("10^"); power == 0)
    return sign * std::pow(10.0, std::stod(text.substr(3)));
  return sign * std::stod(text);
}

std::string round_trip(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

// docs/cli.md's table of ranges is the code's: each end is in the range or not as its bracket
// says, just beyond it is not, and every number setting is in the table once.
TEST(ModelSettingsTest, TheRangesAreTheDocumentedOnes) {
  std::ifstream in(std::string(QUADTUNE_SOURCE_DIR) + "/docs/cli.md");
  std::string line;
  while (std::getline(in, line) && line != "| settings | range |") {
  }
  ASSERT_TRUE(std::getline(in, line));  // |---|---|
  std::set<std::string> documented;
  while (std::getline(in, line) && line.rfind("| `", 0) == 0) {
    const std::size_t bar = line.find(" | ", 2);
    const std::string names = line.substr(2, bar - 2), range = line.substr(bar + 3);
    const bool whole_number = range.rfind("any whole number", 0) == 0;
    const std::size_t comma = range.find(", "), close = range.find_first_of(")]");
    const double low = whole_number ? 0 : range_end(range.substr(1, comma - 1));
    const double high = whole_number ? 0 : range_end(range.substr(comma + 2, close - comma - 2));
    for (std::size_t at = names.find('`'); at != std::string::npos;
         at = names.find('`', names.find('`', at + 1) + 1)) {
      const std::string name = names.substr(at + 1, names.find('`', at + 1) - at - 1);
      EXPECT_TRUE(documented.insert(name).second) << name << " twice";
      if (whole_number) continue;
      const auto accepts = [&](double v) {
        ModelSettings s;
        try {
          set_setting(s, name, round_trip(v));
          return true;
        } catch (const std::invalid_argument&) {
          return false;
        }
      };
      EXPECT_EQ(accepts(low), range[0] == '[') << name << " at " << low;
      EXPECT_EQ(accepts(high), range[close] == ']') << name << " at " << high;
      EXPECT_FALSE(accepts(std::nextafter(low, -INFINITY))) << name;
      EXPECT_FALSE(accepts(std::nextafter(high, INFINITY))) << name;
    }
  }
  std::set<std::string> numbers;
  const nlohmann::json defaults = to_json(ModelSettings{});
  for (const SettingInfo& info : setting_infos())
    if (defaults.at(info.name).is_number()) numbers.insert(info.name);
  EXPECT_EQ(documented, numbers);
}

// The message names the unit, and the value in the unit a user may have meant: a motor_tau of
// 25 (ms) is refused in seconds, where the lag is at most 1 s.
TEST(ModelSettingsTest, AnOutOfRangeValueNamesItsUnit) {
  ModelSettings s;
  std::string m = invalid_argument_message([&] { set_setting(s, "motor_tau", "25"); });
  EXPECT_TRUE(contains(m, "setting motor_tau must be a number in [0, 1] s, got 25")) << m;
  EXPECT_TRUE(contains(m, "its unit is seconds (25 ms would be 0.025 s)")) << m;
  m = invalid_argument_message([&] { set_setting(s, "control_delay", "20"); });
  EXPECT_TRUE(contains(m, "seconds (20 ms would be 0.02 s)")) << m;
  m = invalid_argument_message([&] { set_setting(s, "wind_direction", "90"); });
  EXPECT_TRUE(contains(m,
                       "[-2 pi, 2 pi] rad, got 90: its unit is radians (90 degrees would be "
                       "1.5708 rad)"))
      << m;
  m = invalid_argument_message([&] { set_setting(s, "max_rotor_speed", "6000"); });
  EXPECT_TRUE(contains(m, "(0, 5000] rad/s, got 6000")) << m;
  EXPECT_TRUE(contains(m, "6000 rpm would be 628.319 rad/s")) << m;
  m = invalid_argument_message([&] { set_setting(s, "arm_length", "230"); });
  EXPECT_TRUE(contains(m, "230 mm would be 0.23 m")) << m;
  m = invalid_argument_message([&] { set_setting(s, "wind_speed", "36"); });
  EXPECT_TRUE(contains(m, "[0, 30] m/s, got 36")) << m;
  EXPECT_TRUE(contains(m, "36 km/h would be 10 m/s")) << m;
  m = invalid_argument_message([&] { set_setting(s, "mass_scale", "20"); });
  EXPECT_TRUE(contains(m, "mass_scale must be a number in [0.1, 10], got 20")) << m;
  // No hint where the other unit would be out of range too.
  m = invalid_argument_message([&] { set_setting(s, "motor_tau", "5000"); });
  EXPECT_FALSE(contains(m, "would be")) << m;
  // The edges themselves are in range.
  for (const char* edge : {"motor_tau=1", "control_delay=1", "wind_speed=30", "mass_scale=0.1",
                           "mass_scale=10", "wind_direction=-6.283185307179586", "dt=0.1"})
    EXPECT_NO_THROW(apply_setting_assignment(s, edge)) << edge;
  EXPECT_EQ(to_json(s).at("motor_tau"), 1.0);
}

// A setting that the others leave without effect is refused once all are set, whatever their
// order: the air acts through the drag, the seed seeds noise and turbulence, and a lagged rotor
// is one whatever rotor_model says.
TEST(ModelSettingsTest, ASettingWithoutEffectIsRefused) {
  const auto error_of = [](std::initializer_list<const char*> assignments) {
    ModelSettings s;
    for (const char* a : assignments) apply_setting_assignment(s, a);
    return validate(s);
  };
  EXPECT_TRUE(contains(error_of({"wind_speed=3"}), "wind_speed has no effect without drag"));
  EXPECT_TRUE(contains(error_of({"turbulence=light"}), "turbulence has no effect without drag"));
  EXPECT_EQ(error_of({"wind_speed=3", "drag=0.15"}), "");
  EXPECT_EQ(error_of({"drag=0.15"}), "");  // damping in still air
  EXPECT_TRUE(contains(error_of({"wind_direction=1", "drag=0.15"}),
                       "wind_direction has no effect without wind_speed or turbulence"));
  EXPECT_EQ(error_of({"wind_direction=1", "drag=0.15", "turbulence=light"}), "");
  EXPECT_TRUE(contains(error_of({"disturbance_seed=7"}), "disturbance_seed has no effect"));
  EXPECT_EQ(error_of({"disturbance_seed=7", "noise_angle=1e-3"}), "");
  EXPECT_EQ(error_of({"disturbance_seed=7", "drag=0.1", "turbulence=moderate"}), "");
  EXPECT_EQ(error_of({"disturbance_seed=1"}), "");  // the default, however given
  EXPECT_TRUE(contains(error_of({"rotor_model=saturated", "motor_tau=0.02"}),
                       "rotor_model=saturated has no effect with motor_tau > 0"));
  EXPECT_EQ(error_of({"motor_tau=0.02", "rotor_model=lagged"}), "");
}

// A misspelt name gets the nearest one.
TEST(ModelSettingsTest, AnUnknownNameGetsASuggestion) {
  ModelSettings s;
  std::string m = invalid_argument_message([&] { set_setting(s, "motor_ta", "0.02"); });
  EXPECT_TRUE(contains(m, "unknown setting 'motor_ta' (did you mean motor_tau?) (valid: ")) << m;
  m = invalid_argument_message([&] { set_setting(s, "windspeed", "3"); });
  EXPECT_TRUE(contains(m, "did you mean wind_speed?")) << m;
  m = invalid_argument_message([&] { set_setting(s, "warp", "9"); });
  EXPECT_FALSE(contains(m, "did you mean")) << m;
}

// --- step_count --------------------------------------------------------------------------------

TEST(StepCount, WholeStepsOnly) {
  EXPECT_EQ(step_count(10.0, 1e-3), 10000);
  EXPECT_EQ(step_count(10.0, 2e-3), 5000);
  EXPECT_EQ(step_count(70.0, 1e-3), 70000);
  EXPECT_EQ(step_count(10.0, 0.1), 100);  // 10 / 0.1 is 100 only to rounding
  EXPECT_EQ(step_count(1.0, 1.0), 1);
  for (double dt : {3e-3, 0.0, -1e-3, 20.0, std::numeric_limits<double>::quiet_NaN(),
                    std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(step_count(10.0, dt), std::invalid_argument) << "dt = " << dt;
  }
  EXPECT_TRUE(contains(invalid_argument_message([] { step_count(10.0, 3e-3); }), "divide"));
  EXPECT_TRUE(contains(invalid_argument_message([] { step_count(10.0, -1.0); }), "positive"));
}

// --- problems ----------------------------------------------------------------------------------

const SimulationResult<double>& step_run() {
  static const SimulationResult<double> run = make_quadrotor_problem("step").simulate(kPaperGains);
  return run;
}

TEST(Problems, StepAtPaperGains) {
  const QuadrotorTuningProblem p = make_quadrotor_problem("step");
  EXPECT_EQ(p.dimension(), 12u);
  EXPECT_EQ(p.paper_point(), std::vector<double>(kPaperGains.begin(), kPaperGains.end()));
  EXPECT_EQ(p.lower_bounds(), std::vector<double>(12, 0.0));
  EXPECT_EQ(p.upper_bounds(), gain_upper_bounds(GainLayout::kShared12));
  EXPECT_NEAR(p(p.paper_point()), 0.436295, 1e-4 * 0.436295);  // docs/model.md section 8
  EXPECT_THROW(p(std::vector<double>(11, 1.0)), std::invalid_argument);
}

// The independent layout with duplicated triples is the same controller: the same J, exactly.
TEST(Problems, Step18EqualsStepAtPaperGains) {
  const QuadrotorTuningProblem step = make_quadrotor_problem("step");
  const QuadrotorTuningProblem step18 = make_quadrotor_problem("step18");
  EXPECT_EQ(step18.dimension(), 18u);
  EXPECT_EQ(step18.paper_point(), paper_gains(GainLayout::kIndependent18));
  EXPECT_EQ(step18.upper_bounds(), gain_upper_bounds(GainLayout::kIndependent18));
  EXPECT_EQ(step18(step18.paper_point()), step(step.paper_point()));
  EXPECT_EQ(step18.simulate(step18.paper_point()).rmse, step_run().rmse);
  // Untying x from y changes J.
  std::vector<double> k = step18.paper_point();
  k[3 * kLoopY] = 15.0;  // Kp_y
  EXPECT_NE(step18(k), step(step.paper_point()));
}

struct LoopProblemCase {
  const char* name;
  int first_gain;                  // the tuned triple in the shared layout
  std::vector<int> fitness_loops;  // J = sum of these J_i
};

class LoopProblems : public ::testing::TestWithParam<LoopProblemCase> {};

// Section 7: one triple tuned on `step`, the rest at the paper's values.
TEST_P(LoopProblems, PaperPointGivesTheLoopsJ) {
  const LoopProblemCase& c = GetParam();
  const QuadrotorTuningProblem p = make_quadrotor_problem(c.name);
  ASSERT_EQ(p.dimension(), 3u);
  EXPECT_EQ(p.lower_bounds(), (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_EQ(p.upper_bounds(), (std::vector<double>{40.0, 10.0, 20.0}));
  const auto first = static_cast<std::size_t>(c.first_gain);
  EXPECT_EQ(p.paper_point(), (std::vector<double>{kPaperGains[first], kPaperGains[first + 1],
                                                  kPaperGains[first + 2]}));
  EXPECT_EQ(p.full_gains(p.paper_point()),
            std::vector<double>(kPaperGains.begin(), kPaperGains.end()));

  double expected = 0.0;
  for (int loop : c.fitness_loops) expected += step_run().rmse[static_cast<std::size_t>(loop)];
  EXPECT_EQ(p(p.paper_point()), expected);

  // Moving the tuned triple moves exactly those gains.
  const std::vector<double> x{1.0, 2.0, 3.0};
  const std::vector<double> k = p.full_gains(x);
  for (std::size_t i = 0; i < k.size(); ++i) {
    const double want = (i >= first && i < first + 3) ? x[i - first] : kPaperGains[i];
    EXPECT_EQ(k[i], want) << "gain " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(AllLoops, LoopProblems,
                         ::testing::Values(LoopProblemCase{"loop:position", 0, {kLoopX, kLoopY}},
                                           LoopProblemCase{"loop:altitude", 3, {kLoopZ}},
                                           LoopProblemCase{
                                               "loop:attitude", 6, {kLoopPhi, kLoopTheta}},
                                           LoopProblemCase{"loop:yaw", 9, {kLoopPsi}}),
                         [](const auto& info) {
                           std::string name = info.param.name;
                           return name.substr(name.find(':') + 1);
                         });

TEST(Problems, UnknownNameListsValidOnes) {
  const std::string m = invalid_argument_message([] { make_quadrotor_problem("loop:roll"); });
  EXPECT_TRUE(contains(m, "loop:roll")) << m;
  for (const TuningProblemDefinition& d : quadrotor_problem_definitions())
    EXPECT_TRUE(contains(m, d.name)) << m;
  EXPECT_TRUE(contains(m, "step18")) << m;
  EXPECT_TRUE(contains(m, "loop:yaw")) << m;
}

TEST(Problems, SettingsReachTheProblem) {
  ModelSettings s;
  set_setting(s, "kp_max", "25");
  const QuadrotorTuningProblem p = make_quadrotor_problem("loop:altitude", s);
  EXPECT_EQ(p.upper_bounds(), (std::vector<double>{25.0, 10.0, 20.0}));
  EXPECT_EQ(p.settings().box.kp_max, 25.0);
  ModelSettings bad;
  bad.plant.parameters.mass = -1.0;  // set directly, bypassing set_setting
  EXPECT_THROW(make_quadrotor_problem("step", bad), std::invalid_argument);
}

}  // namespace
}  // namespace quadtune
