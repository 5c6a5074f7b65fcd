#include "quadtune/problems/variant_batch.h"

#include <algorithm>
#include <array>
#include <memory>
#include <stdexcept>

#include "quadtune/plant/flight_batch_simulator.h"
#include "quadtune/problems/quadrotor_simulation.h"

namespace quadtune {
namespace {

using Batch = xsimd::batch<double>;
constexpr std::size_t kLanes = Batch::size;

// The settings with every per-lane value of `lanes` (can_share_lanes) taken from it.
ModelSettings with_lane_values(ModelSettings s, const ModelSettings& lanes) {
  RealismSettings& r = s.plant.realism;
  const RealismSettings& l = lanes.plant.realism;
  r.motor_tau = l.motor_tau;
  r.control_delay = l.control_delay;
  r.noise_position = l.noise_position;
  r.noise_velocity = l.noise_velocity;
  r.noise_angle = l.noise_angle;
  r.noise_rate = l.noise_rate;
  r.disturbance_seed = l.disturbance_seed;
  r.drag = l.drag;
  r.wind_speed = l.wind_speed;
  r.wind_direction = l.wind_direction;
  r.turbulence = l.turbulence;
  r.mass_scale = l.mass_scale;
  r.Ixx_scale = l.Ixx_scale;
  r.Iyy_scale = l.Iyy_scale;
  r.Izz_scale = l.Izz_scale;
  r.thrust_scale = l.thrust_scale;
  r.torque_scale = l.torque_scale;
  return s;
}

LoopGains<Batch> broadcast(const LoopGains<double>& gains) {
  LoopGains<Batch> out;
  for (int loop = 0; loop < kLoopCount; ++loop)
    out[loop] = {Batch(gains[loop].kp), Batch(gains[loop].ki), Batch(gains[loop].kd)};
  return out;
}

// Flies settings that can share lanes and appends their results: through the lanes, a lane whose
// variant has diverged or finished taking the next one (run_refilling_flight_batch, retarget).
void fly_group(std::span<const ModelSettings> group, const ReferenceTable& table,
               const LoopGains<Batch>& gains, long table_steps,
               std::span<const ResidualSink> residuals,
               std::vector<SimulationResult<double>>& out) {
  const ModelSettings& first = group.front();
  const QuadrotorParameters& p = first.plant.parameters;
  const DecentralizedPid<Batch> pid(gains, first.pid, p.mass, p.gravity);
  std::vector<PlantSettings> plants;
  std::vector<std::shared_ptr<const DisturbanceTable>> tables;
  std::vector<FlightDisturbances> disturbances;
  std::vector<ControlSchedule> schedules;
  for (const ModelSettings& s : group) {
    plants.push_back(s.plant);
    tables.push_back(shared_disturbance_table(s.plant, table_steps));
    disturbances.push_back(tables.back()->view());
    schedules.push_back(control_schedule(s.plant));
  }
  const std::size_t lanes = std::min(kLanes, group.size());
  const auto results = with_flight_kind(first.plant, [&](auto lagged, auto sampled) {
    FlightStepper<DecentralizedPid<Batch>, decltype(lagged)::value, decltype(sampled)::value, Batch>
        stepper(std::span<const PlantSettings>(plants).first(lanes), pid, table,
                std::span<const FlightDisturbances>(disturbances).first(lanes),
                std::span<const ControlSchedule>(schedules).first(lanes));
    auto load = [&](std::size_t lane, std::size_t variant) {
      stepper.retarget(lane, plants[variant], disturbances[variant], schedules[variant]);
    };
    const double divergence = first.plant.divergence_angle, hover = hover_rotor_speed(p);
    if (residuals.empty())
      return run_refilling_flight_batch(stepper, divergence, hover, group.size(), load);
    return run_refilling_flight_batch(stepper, divergence, hover, group.size(), load, nullptr,
                                      LaneResidualRecorder(residuals));
  });
  out.insert(out.end(), results.begin(), results.end());
}

}  // namespace

bool can_share_lanes(const ModelSettings& a, const ModelSettings& b) {
  const RealismSettings &ra = a.plant.realism, &rb = b.plant.realism;
  return ra.lagged() == rb.lagged() && ra.has_noise() == rb.has_noise() &&
         ra.has_drag() == rb.has_drag() && with_lane_values(a, b) == b;
}

std::vector<SimulationResult<double>> simulate_variants_batch(
    std::span<const ModelSettings> settings, const ReferenceTable& table,
    const LoopGains<double>& gains, long table_steps, std::span<const ResidualSink> residuals) {
  if (table_steps == 0) table_steps = table.steps();
  if (table_steps < table.steps())
    throw std::invalid_argument("the disturbance tables must cover the flight");
  if (!residuals.empty() && residuals.size() != settings.size())
    throw std::invalid_argument("one residual sink per flight, or none");
  const LoopGains<Batch> lanes = broadcast(gains);
  std::vector<SimulationResult<double>> out;
  out.reserve(settings.size());
  std::size_t first = 0;
  while (first < settings.size()) {
    std::size_t end = first + 1;
    while (end < settings.size() && can_share_lanes(settings[first], settings[end])) ++end;
    fly_group(settings.subspan(first, end - first), table, lanes, table_steps,
              residuals.empty() ? residuals : residuals.subspan(first, end - first), out);
    first = end;
  }
  return out;
}

}  // namespace quadtune
