#include "quadtune/problems/variants.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <system_error>

#include "quadtune/optimizers/random.h"

namespace quadtune {
namespace {

// The shortest text that parses back to exactly v.
std::string round_trip_text(double v) {
  char text[64];
  const auto [end, error] = std::to_chars(text, text + sizeof text, v);
  if (error != std::errc()) throw std::logic_error("a number that does not print");
  return std::string(text, end);
}

// Uniform in [low, high): Random::uniform(low, high) can round up to `high` itself.
double uniform_below(Random& random, double low, double high) {
  const double v = random.uniform(low, high);
  return v < high ? v : std::nextafter(high, low);
}

// docs/model.md section 10, the table of `flight`, in its order. Every draw comes from `random`, in
// a fixed order, so the set is a function of its seed alone.
Variant draw_flight_variant(Random& random, std::size_t index) {
  constexpr double kControlDelays[] = {0.0, 0.002, 0.004};  // s, uniform on {0, 2, 4} ms
  Variant v;
  v.index = index;
  auto set = [&v](const char* name, std::string value) {
    v.assignments.emplace_back(name, std::move(value));
  };
  auto number = [&set](const char* name, double value) { set(name, round_trip_text(value)); };
  // Rotor model: lagged, motor_tau ~ U[0.0125, 0.05] s, W_max = 400 rad/s.
  set("rotor_model", "lagged");
  number("motor_tau", random.uniform(0.0125, 0.05));
  number("max_rotor_speed", 400.0);
  // Controller: 500 Hz, control_delay uniform on {0, 2, 4} ms.
  number("control_rate", 500.0);
  number("control_delay", kControlDelays[random.index(3)]);
  // Noise.
  number("noise_position", 5e-3);
  number("noise_velocity", 1e-2);
  number("noise_angle", 1e-3);
  number("noise_rate", 1e-2);
  // Wind: drag 0.15, wind_speed ~ U[0, 3] m/s, wind_direction ~ U[0, 2 pi), light turbulence.
  number("drag", 0.15);
  number("wind_speed", random.uniform(0.0, 3.0));
  number("wind_direction", uniform_below(random, 0.0, 2.0 * std::numbers::pi));
  set("turbulence", "light");
  // Model error: the inertial scales ~ U[0.8, 1.2], thrust and torque ~ U[0.9, 1.1].
  for (const char* name : {"mass_scale", "Ixx_scale", "Iyy_scale", "Izz_scale"})
    number(name, random.uniform(0.8, 1.2));
  for (const char* name : {"thrust_scale", "torque_scale"}) number(name, random.uniform(0.9, 1.1));
  // The variant's own noise and turbulence sequences.
  set("disturbance_seed", std::to_string(random.next()));
  return v;
}

}  // namespace

VariantSet draw_flight_variants(std::size_t count, std::uint64_t set_seed) {
  VariantSet set{"flight", set_seed, {}};
  Random random(set_seed);
  for (std::size_t i = 0; i < count; ++i) set.variants.push_back(draw_flight_variant(random, i));
  return set;
}

const VariantSet& training_set() {
  static const VariantSet set = draw_flight_variants(kTrainingVariants, kTrainingSetSeed);
  return set;
}

const VariantSet& test_set() {
  static const VariantSet set = draw_flight_variants(kTestVariants, kTestSetSeed);
  return set;
}

ModelSettings apply_variant(ModelSettings base, const Variant& variant) {
  for (const auto& [name, value] : variant.assignments) set_setting(base, name, value);
  if (const std::string error = validate(base); !error.empty())
    throw std::invalid_argument("variant " + std::to_string(variant.index) + ": " + error);
  return base;
}

}  // namespace quadtune
