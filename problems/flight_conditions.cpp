#include "quadtune/problems/flight_conditions.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include "quadtune/optimizers/random.h"
#include "quadtune/plant/turbulence.h"

namespace quadtune {
namespace {

// A child seed per stream, so that noise and turbulence never share draws (splitmix64).
std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// How many noise instants a flight of `steps` steps has: its nodes, or its control instants.
long noise_instants(const PlantSettings& settings, long steps) {
  const ControlSchedule schedule = control_schedule(settings);
  return schedule.period > 0 ? steps / schedule.period + 1 : steps + 1;
}

std::vector<double> measurement_noise(const RealismSettings& r, long instants) {
  const double sigma[kPlantStateSize] = {r.noise_position, r.noise_position, r.noise_position,
                                         r.noise_velocity, r.noise_velocity, r.noise_velocity,
                                         r.noise_angle,    r.noise_angle,    r.noise_angle,
                                         r.noise_rate,     r.noise_rate,     r.noise_rate};
  Random random(stream_seed(r.disturbance_seed, 0));
  std::vector<double> noise;
  noise.reserve(static_cast<std::size_t>(instants * kPlantStateSize));
  for (long k = 0; k < instants; ++k)
    for (double s : sigma) noise.push_back(s * random.normal());
  return noise;
}

// The mean wind along (cos, sin, 0) plus the Dryden components u (along it), v (across it, to
// its left) and w (up), during steps 0..steps.
std::vector<double> air_velocity(const RealismSettings& r, double dt, long steps) {
  const DrydenLevel level = dryden_level(r.turbulence);
  const double speed = std::max(r.wind_speed, 1.0);  // the frozen-field speed V
  DrydenFirstOrder u(level.sigma_horizontal, level.length_horizontal / speed, dt);
  DrydenSecondOrder v(level.sigma_horizontal, level.length_horizontal / speed, dt);
  DrydenSecondOrder w(level.sigma_vertical, level.length_vertical / speed, dt);
  const bool turbulent = r.turbulence != Turbulence::kNone;
  Random random(stream_seed(r.disturbance_seed, 1));
  auto normal = [&random] { return random.normal(); };
  if (turbulent) {
    u.start(normal);
    v.start(normal);
    w.start(normal);
  }
  const double c = std::cos(r.wind_direction), s = std::sin(r.wind_direction);
  std::vector<double> wind;
  wind.reserve(static_cast<std::size_t>(3 * (steps + 1)));
  for (long n = 0; n <= steps; ++n) {
    if (turbulent && n > 0) {
      u.step(normal);
      v.step(normal);
      w.step(normal);
    }
    const double along = r.wind_speed + u.value(), across = v.value();
    wind.insert(wind.end(), {along * c - across * s, along * s + across * c, w.value()});
  }
  return wind;
}

}  // namespace

std::optional<long> whole_steps(double seconds, double dt) {
  const double exact = seconds / dt;
  const double rounded = std::round(exact);
  if (!std::isfinite(exact) || rounded > 1e15 ||
      std::abs(exact - rounded) > 1e-9 * std::max(1.0, rounded))
    return std::nullopt;
  return static_cast<long>(rounded);
}

ControlSchedule control_schedule(const PlantSettings& settings) {
  const RealismSettings& r = settings.realism;
  if (!r.sampled()) return {};
  return {whole_steps(1.0 / r.control_rate, settings.dt).value_or(1),
          whole_steps(r.control_delay, settings.dt).value_or(0)};
}

DisturbanceTable make_disturbance_table(const PlantSettings& settings, long steps) {
  const RealismSettings& r = settings.realism;
  const long instants = noise_instants(settings, steps);
  require_memory(8.0 * (r.has_noise() ? 12.0 * static_cast<double>(instants) : 0.0) +
                     8.0 * (r.has_drag() ? 3.0 * static_cast<double>(steps + 1) : 0.0),
                 "the disturbance tables");
  DisturbanceTable table;
  if (r.has_noise()) table.noise = measurement_noise(r, instants);
  if (r.has_drag()) table.wind = air_velocity(r, settings.dt, steps);
  return table;
}

std::shared_ptr<const DisturbanceTable> shared_disturbance_table(const PlantSettings& settings,
                                                                 long steps) {
  const RealismSettings& r = settings.realism;
  // Everything the tables depend on; the drag's value does not change them, only whether any.
  using Key = std::tuple<std::uint64_t, double, double, double, double, long, bool, double, double,
                         int, double, long>;
  const Key key{r.disturbance_seed, r.noise_position,
                r.noise_velocity,   r.noise_angle,
                r.noise_rate,       noise_instants(settings, steps),
                r.has_drag(),       r.wind_speed,
                r.wind_direction,   static_cast<int>(r.turbulence),
                settings.dt,        steps};
  static std::mutex mutex;
  static std::map<Key, std::shared_ptr<const DisturbanceTable>> tables;
  const std::lock_guard<std::mutex> lock(mutex);
  std::shared_ptr<const DisturbanceTable>& table = tables[key];
  if (!table)
    table = std::make_shared<const DisturbanceTable>(make_disturbance_table(settings, steps));
  return table;
}

}  // namespace quadtune
