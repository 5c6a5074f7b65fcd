#include "quadtune/reports/held_out_data.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quadtune::reports {
namespace {

[[noreturn]] void malformed(const std::string& what) {
  throw std::invalid_argument("'held_out' " + what);
}

unsigned long long count(const nlohmann::json& object, const char* key, const std::string& where) {
  const auto it = object.find(key);
  // A count is a JSON integer at or above 0 (a float such as 1e30 has no integer value:
  // converting it would be undefined behaviour).
  if (it == object.end() || !it->is_number_integer() ||
      (!it->is_number_unsigned() && it->get<long long>() < 0))
    malformed(where + key + " is not a non-negative integer");
  return it->get<unsigned long long>();
}

double rate(const nlohmann::json& object, const char* key, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) malformed(where + key + " is not a number");
  const double r = it->get<double>();
  if (!(r >= 0.0 && r <= 1.0)) malformed(where + key + " is outside [0, 1]");
  return r;
}

// A finite number, or nullopt for null (no survivor); absent counts as null.
std::optional<double> optional_number(const nlohmann::json& object, const char* key,
                                      const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) return std::nullopt;
  if (!it->is_number() || !std::isfinite(it->get<double>()))
    malformed(where + key + " is neither a finite number nor null");
  return it->get<double>();
}

HeldOutTrajectory parse_trajectory(const std::string& name, const nlohmann::json& j) {
  const std::string where = "trajectory " + name + ": ";
  if (!j.is_object()) malformed(where + "is not an object");
  HeldOutTrajectory t;
  t.name = name;
  t.flights = count(j, "flights", where);
  t.failures = count(j, "failures", where);
  if (t.failures > t.flights) malformed(where + "has more failures than flights");
  t.failure_rate = rate(j, "failure_rate", where);
  t.mean_j = optional_number(j, "mean_J", where);
  t.worst_j = optional_number(j, "worst_J", where);
  t.cvar_j = optional_number(j, "cvar_J", where);
  t.mean_effort = optional_number(j, "mean_effort", where);
  t.mean_saturation = optional_number(j, "mean_saturation", where);
  return t;
}

}  // namespace

const HeldOutTrajectory* HeldOut::find(const std::string& trajectory) const {
  for (const HeldOutTrajectory& t : trajectories)
    if (t.name == trajectory) return &t;
  return nullptr;
}

std::optional<HeldOut> parse_held_out(const nlohmann::json& record) {
  const auto it = record.find("held_out");
  if (it == record.end() || it->is_null()) return std::nullopt;
  const nlohmann::json& j = *it;
  if (!j.is_object()) malformed("is not an object");
  HeldOut h;
  if (const auto d = j.find("distribution"); d != j.end() && d->is_string())
    h.distribution = d->get<std::string>();
  h.set_seed = count(j, "set_seed", "");
  h.variants = count(j, "variants", "");
  h.flights = count(j, "flights", "");
  h.failures = count(j, "failures", "");
  if (h.failures > h.flights) malformed("has more failures than flights");
  h.failure_rate = rate(j, "failure_rate", "");
  h.mean_j = optional_number(j, "mean_J", "");
  if (const auto s = j.find("seconds"); s != j.end() && s->is_number())
    h.seconds = s->get<double>();
  const auto trajectories = j.find("trajectories");
  if (trajectories == j.end() || !trajectories->is_object() || trajectories->empty())
    malformed("has no trajectories object");
  // The agreed order first, then any other trajectory by name (a later writer's).
  for (const std::string& name : kHeldOutTrajectories)
    if (const auto t = trajectories->find(name); t != trajectories->end())
      h.trajectories.push_back(parse_trajectory(name, *t));
  for (const auto& [name, value] : trajectories->items())
    if (std::find(kHeldOutTrajectories.begin(), kHeldOutTrajectories.end(), name) ==
        kHeldOutTrajectories.end())
      h.trajectories.push_back(parse_trajectory(name, value));
  return h;
}

}  // namespace quadtune::reports
