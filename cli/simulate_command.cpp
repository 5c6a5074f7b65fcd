// `quadtune simulate --scenario S --gains G [--json] [--csv FILE]` (DESIGN.md section 5).

#include <fmt/core.h>
#include <fmt/os.h>

#include <unistd.h>
#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <system_error>
#include <vector>

#include "campaign/version.h"
#include "cli/assignments.h"
#include "cli/command.h"
#include "problems/fitness.h"
#include "problems/flight_metrics.h"
#include "problems/flight_recording.h"
#include "problems/model_settings.h"

namespace quadtune::cli {
namespace {

struct SimulateOptions {
  std::string scenario;
  std::string gains = "paper";
  std::string dt;
  std::vector<std::string> settings;
  bool json = false;
  std::string csv_path;
};

constexpr const char* kCsvHeader =
    "t,x,y,z,vx,vy,vz,phi,theta,psi,phi_rate,theta_rate,psi_rate,"
    "x_d,y_d,z_d,psi_d,x_f,y_f,z_f,psi_f,phi_c,theta_c,u1,u2,u3,u4,W1,W2,W3,W4,wind_x,wind_y,"
    "wind_z,x_m,y_m,z_m,vx_m,vy_m,vz_m,phi_m,theta_m,psi_m,phi_rate_m,theta_rate_m,psi_rate_m";

// The CSV time series. To a file it is written beside its final path and renamed into place
// only once complete, so that a failed run never leaves a half-written file; `--csv -` streams it
// to stdout instead.
class CsvTimeSeries {
 public:
  explicit CsvTimeSeries(std::string path) : path_(std::move(path)) {
    if (to_stdout()) {
      file_ = stdout;
    } else {
      temporary_ = path_ + ".partial." + std::to_string(::getpid());
      file_ = std::fopen(temporary_.c_str(), "w");
      if (!file_) fail(std::strerror(errno));
    }
    fmt::print(file_, "{}\n", kCsvHeader);
  }
  CsvTimeSeries(const CsvTimeSeries&) = delete;
  CsvTimeSeries& operator=(const CsvTimeSeries&) = delete;
  ~CsvTimeSeries() {
    if (file_ && !to_stdout()) {
      std::fclose(file_);
      std::remove(temporary_.c_str());
    }
  }

  void write_row(const FlightSample& s) {
    try {
      fmt::print(file_, "{}", s.t);
      for (double v : s.state) fmt::print(file_, ",{}", v);
      fmt::print(file_, ",{},{},{},{}", s.raw.x, s.raw.y, s.raw.z, s.raw.psi);
      for (double v : s.filtered) fmt::print(file_, ",{}", v);
      fmt::print(file_, ",{},{},{},{},{},{}", s.phi_command, s.theta_command, s.body.u1, s.body.u2,
                 s.body.u3, s.body.u4);
      for (double v : s.rotor_speeds) fmt::print(file_, ",{}", v);
      for (double v : s.wind) fmt::print(file_, ",{}", v);
      for (double v : s.measured) fmt::print(file_, ",{}", v);
      fmt::print(file_, "\n");
    } catch (const std::system_error& e) {  // a full disk, or EFBIG
      fail(e.code().message());
    }
  }

  void commit() {
    if (to_stdout()) {
      if (std::fflush(stdout) != 0 || std::ferror(stdout)) fail(std::strerror(errno));
      file_ = nullptr;
      return;
    }
    const bool write_failed = std::ferror(file_) != 0;
    const bool close_failed = std::fclose(file_) != 0;
    file_ = nullptr;
    if (write_failed || close_failed || std::rename(temporary_.c_str(), path_.c_str()) != 0) {
      const std::string reason = std::strerror(errno);
      std::remove(temporary_.c_str());
      fail(reason);
    }
  }

 private:
  bool to_stdout() const { return path_ == "-"; }
  [[noreturn]] void fail(const std::string& reason) const {
    throw UsageError(to_stdout() ? "cannot write the CSV to stdout: " + reason
                                 : "cannot write CSV file '" + path_ + "': " + reason);
  }

  std::string path_;
  std::string temporary_;
  std::FILE* file_ = nullptr;
};

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nullptr;
}

// The time series of the x, y, z and psi channels, for the step metrics (MODEL.md 9.6).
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

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? number_or_null(*v) : nlohmann::json(nullptr);
}

// MODEL.md 9.6: effort and saturation, and for `step` each channel's step response.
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

// `--gains`: "paper", 12 gains in the shared layout or 18 in the independent one (step18's).
struct Gains {
  GainLayout layout = GainLayout::kShared12;
  std::vector<double> values;
};

Gains parse_simulate_gains(const std::string& text) {
  if (text == "paper") return {GainLayout::kShared12, paper_gains(GainLayout::kShared12)};
  const auto count = static_cast<std::size_t>(std::count(text.begin(), text.end(), ',')) + 1;
  if (count != 12 && count != 18)
    throw UsageError(
        "expected 12 comma-separated gains (Kp Ki Kd for xy, z, phitheta, psi), 18 "
        "(Kp Ki Kd for x, y, z, phi, theta, psi: step18's layout) or 'paper', got " +
        std::to_string(count));
  const GainLayout layout = count == 18 ? GainLayout::kIndependent18 : GainLayout::kShared12;
  return {layout, parse_gains(text, layout)};
}

int run_simulate(const SimulateOptions& options) {
  // Flags that contradict each other, before anything else.
  if (!options.dt.empty())
    for (const std::string& assignment : options.settings)
      if (assignment_name(assignment) == "dt")
        throw UsageError("--dt " + options.dt + " and --set " + assignment +
                         " both set the step: give one");
  if (options.json && options.csv_path == "-")
    throw UsageError("--json and --csv - both write to stdout: give one, or --csv FILE");

  ModelSettings settings = settings_of(options.settings);
  if (!options.dt.empty()) set_setting(settings, "dt", options.dt);
  if (const std::string error = validate(settings); !error.empty())
    throw std::invalid_argument(error);

  const Trajectory trajectory = make_scenario(options.scenario);
  const Gains gains = parse_simulate_gains(options.gains);
  // One flight flown once: the prefilter integrated as it goes, no table
  // (plant/reference_stream.h).
  const ReferenceStream references(trajectory, settings.plant.prefilter, settings.plant.dt);
  const LoopGains<double> loop_gains =
      expand_gains(gains.layout, std::span<const double>(gains.values));

  std::unique_ptr<CsvTimeSeries> csv;
  if (!options.csv_path.empty()) csv = std::make_unique<CsvTimeSeries>(options.csv_path);
  // The step metrics are for `step` (MODEL.md 9.6), whose raw references are the targets.
  std::unique_ptr<ChannelSeries> step;
  if (options.json && options.scenario == "step") step = std::make_unique<ChannelSeries>();
  const SimulationResult<double> run =
      simulate_recorded(settings, references, loop_gains, [&](const FlightSample& sample) {
        if (csv) csv->write_row(sample);
        if (step) step->add(sample);
      });
  if (csv) csv->commit();
  // With `--csv -`, stdout carries the CSV alone.
  const bool summary = options.csv_path != "-";
  const double j =
      fitness(run, kJointFitnessLoops, settings.divergence_penalty, settings.effort_weight);

  if (options.json) {
    nlohmann::ordered_json rmse = nlohmann::ordered_json::object();
    for (int loop = 0; loop < kLoopCount; ++loop)
      rmse[loop_name(loop)] = run.rmse.empty() ? nullptr : number_or_null(run.rmse[loop]);
    const nlohmann::ordered_json out = {
        {"scenario", options.scenario},
        {"J", j},
        {"rmse", rmse},
        {"diverged", run.diverged},
        {"t_fail", run.diverged ? nlohmann::json(run.failure_time) : nlohmann::json(nullptr)},
        {"steps", run.steps},
        {"planned_steps", run.planned_steps},
        {"T", run.duration},
        {"dt", settings.plant.dt},
        {"gains", gains.values},
        {"metrics", metrics_json(run, step.get())},
        {"version", git_revision()},
    };
    fmt::print("{}\n", out.dump());
    return 0;
  }
  if (!summary) return 0;
  if (run.diverged) {
    fmt::print("{:<8} diverged at t = {:.3f} s of {} s: J = {:.6g}\n", options.scenario,
               run.failure_time, run.duration, j);
  } else {
    fmt::print("{:<8} J = {:.6g}  (J_x {:.6g}, J_y {:.6g}, J_z {:.6g}, J_psi {:.6g})\n",
               options.scenario, j, run.rmse[kLoopX], run.rmse[kLoopY], run.rmse[kLoopZ],
               run.rmse[kLoopPsi]);
  }
  return 0;
}

}  // namespace

void add_simulate_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* sim = app.add_subcommand(
      "simulate", "Simulate the closed loop for one gain vector on one scenario and print its J");
  std::string scenarios;
  for (const std::string& s : scenario_names()) scenarios += (scenarios.empty() ? "" : ", ") + s;
  sim->add_option("--scenario", options->scenario, "Scenario: " + scenarios)->required();
  sim->add_option("--gains", options->gains,
                  "'paper', 12 comma-separated gains [Kp Ki Kd for xy, z, phitheta, psi] or 18 "
                  "[Kp Ki Kd for x, y, z, phi, theta, psi] (step18's layout); write "
                  "--gains=-1,... for a leading minus")
      ->capture_default_str();
  sim->add_option("--dt", options->dt,
                  "RK4 step in seconds (default 0.001); the same as --set dt=DT, so not both");
  sim->add_option("--set", options->settings,
                  "Model setting name=value, repeatable, each name once (see `quadtune list`)");
  sim->add_flag("--json", options->json,
                "Print one JSON object: scenario, J, rmse{x,y,z,phi,theta,psi}, diverged, "
                "t_fail, steps, metrics{effort, saturation; for step overshoot_percent, "
                "rise_time, settling_time per channel x, y, z, psi}");
  sim->add_option(
      "--csv", options->csv_path,
      std::string("Write the time series to FILE (- for stdout, which then holds the CSV "
                  "alone), columns: ") +
          kCsvHeader +
          " (_d raw reference, _f prefiltered, _c attitude command, u acting inputs, W rotor "
          "speeds, wind the air's velocity, _m the state the controller measured)");
  sim->callback([&action, options] { action = [options] { return run_simulate(*options); }; });
}

}  // namespace quadtune::cli
