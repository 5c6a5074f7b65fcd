#include "quadtune/problems/scenario_flight.h"

#include <algorithm>

#include <cmath>
#include <optional>
#include <vector>

#include "quadtune/controllers/gains.h"
#include "quadtune/plant/reference_stream.h"
#include "quadtune/plant/trajectory.h"
#include "quadtune/problems/fitness.h"
#include "quadtune/problems/flight_metrics.h"

namespace quadtune {
namespace {

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nullptr;
}

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? number_or_null(*v) : nlohmann::json(nullptr);
}

// The time series of the x, y, z and psi channels, for the step metrics (docs/model.md
// section 9.6).
struct ChannelSeries {
  std::vector<double> t;
  std::array<std::vector<double>, kReferenceChannels> y;
  RawReference target;

  void add(const FlightSample& s) {
    if (s.t == 0.0) return;  // the samples are j = 1..K
    t.push_back(s.t);
    const double values[kReferenceChannels] = {s.state[kX], s.state[kY], s.state[kZ],
                                               s.state[kPsi]};
    for (int c = 0; c < kReferenceChannels; ++c) y[c].push_back(values[c]);
    target = s.raw;
  }
};

// docs/model.md section 9.6: effort and saturation, and for `step` each channel's step response.
nlohmann::ordered_json metrics_json(const SimulationResult<double>& run,
                                    const ChannelSeries* step) {
  nlohmann::ordered_json metrics = {{"effort", number_or_null(run.effort)},
                                    {"saturation", run.saturation}};
  if (!step) return metrics;
  const char* const names[kReferenceChannels] = {"x", "y", "z", "psi"};
  const double targets[kReferenceChannels] = {step->target.x, step->target.y, step->target.z,
                                              step->target.psi};
  nlohmann::ordered_json overshoot, rise, settling;
  for (int c = 0; c < kReferenceChannels; ++c) {
    const StepResponse r = step_response(step->t, step->y[c], 0.0, targets[c]);
    overshoot[names[c]] = optional_number(r.overshoot_percent);
    rise[names[c]] = optional_number(r.rise_time);
    settling[names[c]] = optional_number(r.settling_time);
  }
  metrics["overshoot_percent"] = overshoot;
  metrics["rise_time"] = rise;
  metrics["settling_time"] = settling;
  return metrics;
}

}  // namespace

const std::array<const char*, kFlightColumnCount>& flight_columns() {
  static const std::array<const char*, kFlightColumnCount> columns = {
      "t",         "x",          "y",        "z",          "vx",
      "vy",        "vz",         "phi",      "theta",      "psi",
      "phi_rate",  "theta_rate", "psi_rate", "x_d",        "y_d",
      "z_d",       "psi_d",      "x_f",      "y_f",        "z_f",
      "psi_f",     "phi_c",      "theta_c",  "u1",         "u2",
      "u3",        "u4",         "W1",       "W2",         "W3",
      "W4",        "wind_x",     "wind_y",   "wind_z",     "x_m",
      "y_m",       "z_m",        "vx_m",     "vy_m",       "vz_m",
      "phi_m",     "theta_m",    "psi_m",    "phi_rate_m", "theta_rate_m",
      "psi_rate_m"};
  return columns;
}

std::array<double, kFlightColumnCount> flight_column_values(const FlightSample& s) {
  std::array<double, kFlightColumnCount> v{};
  std::size_t i = 0;
  auto add = [&](double value) { v[i++] = value; };
  add(s.t);
  for (double x : s.state) add(x);
  for (double x : {s.raw.x, s.raw.y, s.raw.z, s.raw.psi}) add(x);
  for (double x : s.filtered) add(x);
  for (double x : {s.phi_command, s.theta_command, s.body.u1, s.body.u2, s.body.u3, s.body.u4})
    add(x);
  for (double x : s.rotor_speeds) add(x);
  for (double x : s.wind) add(x);
  for (double x : s.measured) add(x);
  return v;
}

FlightGains flight_gains(std::span<const double> values) {
  if (values.size() != 12 && values.size() != 18)
    throw std::invalid_argument(
        "expected 12 gains (Kp Ki Kd for xy, z, phitheta, psi), 18 (Kp Ki Kd for x, y, z, phi, "
        "theta, psi: step18's layout) or 'paper', got " +
        std::to_string(values.size()));
  return {values.size() == 18 ? GainLayout::kIndependent18 : GainLayout::kShared12,
          {values.begin(), values.end()}};
}

FlightGains parse_flight_gains(const std::string& text) {
  if (text == "paper") return {GainLayout::kShared12, paper_gains(GainLayout::kShared12)};
  std::vector<double> values = parse_gain_list(text);
  const std::size_t count = values.size();
  if (count != 12 && count != 18)
    throw std::invalid_argument(
        "expected 12 comma-separated gains (Kp Ki Kd for xy, z, phitheta, psi), 18 (Kp Ki Kd for "
        "x, y, z, phi, theta, psi: step18's layout) or 'paper', got " +
        std::to_string(count));
  const GainLayout layout = count == 18 ? GainLayout::kIndependent18 : GainLayout::kShared12;
  return {layout, std::move(values)};
}

nlohmann::ordered_json fly_scenario(const std::string& scenario, const FlightGains& gains,
                                    const ModelSettings& settings, const FlightSampleSink& sink) {
  const Trajectory trajectory = make_scenario(scenario);
  // One flight flown once: the prefilter integrated as it goes, no table
  // (plant/reference_stream.h).
  const ReferenceStream references(trajectory, settings.plant.prefilter, settings.plant.dt);
  const LoopGains<double> loop_gains =
      expand_gains(gains.layout, std::span<const double>(gains.values));
  // The step metrics are for `step` (docs/model.md section 9.6), whose raw references are the
  // targets.
  std::optional<ChannelSeries> step;
  if (scenario == "step") step.emplace();
  const SimulationResult<double> run =
      simulate_recorded(settings, references, loop_gains, [&](const FlightSample& sample) {
        if (sink) sink(sample);
        if (step) step->add(sample);
      });
  const double j =
      fitness(run, kJointFitnessLoops, settings.divergence_penalty, settings.effort_weight);
  nlohmann::ordered_json rmse = nlohmann::ordered_json::object();
  for (int loop = 0; loop < kLoopCount; ++loop)
    rmse[loop_name(loop)] = run.rmse.empty() ? nullptr : number_or_null(run.rmse[loop]);
  return {
      {"scenario", scenario},
      {"J", j},
      {"rmse", rmse},
      {"diverged", run.diverged},
      {"t_fail", run.diverged ? nlohmann::json(run.failure_time) : nlohmann::json(nullptr)},
      {"steps", run.steps},
      {"planned_steps", run.planned_steps},
      {"T", run.duration},
      {"dt", settings.plant.dt},
      {"gains", gains.values},
      {"metrics", metrics_json(run, step ? &*step : nullptr)},
  };
}

}  // namespace quadtune
