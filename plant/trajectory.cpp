#include "quadtune/plant/trajectory.h"
#include "quadtune/util/join.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace quadtune {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kYawReference = kPi / 6;

struct ScenarioEntry {
  const char* name;
  const char* description;
  Trajectory (*make)();
};

// `step`: the training scenario, T = 10 s [resolved: the paper does not state it].
Trajectory step() {
  return Trajectory::constant("step", {1.0, 1.0, 1.0, kYawReference}, 10.0);
}

// Paper Table II, T1, read so that x_d and y_d are continuous where they switch on [resolved].
Trajectory figure8() {
  return Trajectory("figure8", 70.0, [](double t) {
    if (t < 30.0) return RawReference{0.0, 0.0, 4.0, kYawReference};
    return RawReference{std::cos(kPi * t / 20.0), -std::sin(2.0 * kPi * t / 20.0), 4.0,
                        kYawReference};
  });
}

// Paper Table II, T2.
RawReference helix_reference(double t) {
  if (t < 40.0) return RawReference{0.0, 0.0, 0.0, kYawReference};
  return RawReference{std::cos(2.0 * kPi * t / 10.0), std::sin(2.0 * kPi * t / 10.0), 0.1 * t,
                      kYawReference};
}

Trajectory helix() {
  return Trajectory("helix", 60.0, helix_reference);
}

// docs/model.md section 11: the training flight that carries the helix's hazard, climb(t) =
// helix(t + 35 s) on 10 s. It hovers at the origin for 5 s, so that the integrators hold the
// vehicle against the wind, then the reference jumps to (1, 0, 4) m and climbs in a circle of
// radius 1 m.
Trajectory climb() {
  return Trajectory("climb", 10.0, [](double t) { return helix_reference(t + 35.0); });
}

// Paper Table II, T3: corners (0,0) -> (2,0) at 10 s -> (2,2) at 20 s -> (0,2) at 40 s -> (0,0)
// at 60 s, at 4 m.
Trajectory square() {
  return Trajectory("square", 80.0, [](double t) {
    const double x = (t >= 10.0 && t < 40.0) ? 2.0 : 0.0;
    const double y = (t >= 20.0 && t < 60.0) ? 2.0 : 0.0;
    return RawReference{x, y, 4.0, kYawReference};
  });
}

const ScenarioEntry kScenarios[] = {
    {"step", "T = 10 s; x_d = y_d = z_d = 1 m, psi_d = pi/6 from t = 0 (the training scenario)",
     step},
    {"figure8", "T = 70 s; hover at 4 m, then a figure eight from t = 30 s (paper Table II, T1)",
     figure8},
    {"helix", "T = 60 s; from t = 40 s a climbing circle of radius 1 m (paper Table II, T2)",
     helix},
    {"square", "T = 80 s; a 2 m square at 4 m, one corner every 10-20 s (paper Table II, T3)",
     square},
    {"climb",
     "T = 10 s; helix(t + 35 s): hover, then from t = 5 s the climbing circle (docs/model.md "
     "section "
     "11, a training flight)",
     climb},
};

const ScenarioEntry* find_scenario(std::string_view name) {
  for (const ScenarioEntry& entry : kScenarios)
    if (name == entry.name) return &entry;
  return nullptr;
}

}  // namespace

Trajectory Trajectory::constant(std::string name, RawReference hold, double duration) {
  return Trajectory(std::move(name), duration, [hold](double) { return hold; });
}

const std::vector<std::string>& scenario_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (const ScenarioEntry& entry : kScenarios) all.emplace_back(entry.name);
    return all;
  }();
  return names;
}

std::string scenario_description(std::string_view name) {
  const ScenarioEntry* entry = find_scenario(name);
  return entry ? entry->description : "";
}

Trajectory make_scenario(std::string_view name) {
  if (const ScenarioEntry* entry = find_scenario(name)) return entry->make();
  throw std::invalid_argument("unknown scenario '" + std::string(name) +
                              "' (valid: " + join_names(scenario_names()) + ")");
}

}  // namespace quadtune
