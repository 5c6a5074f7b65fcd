// `quadtune simulate --scenario S --gains G [--json] [--csv FILE]` (docs/cli.md).

#include <fmt/core.h>
#include <fmt/os.h>

#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "quadtune/campaign/version.h"
#include "quadtune/cli/assignments.h"
#include "quadtune/cli/command.h"
#include "quadtune/plant/trajectory.h"
#include "quadtune/problems/model_settings.h"
#include "quadtune/problems/scenario_flight.h"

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

// The --csv header: the columns of problems/scenario_flight.h.
std::string csv_header() {
  std::string header;
  for (const char* column : flight_columns()) {
    if (!header.empty()) header += ',';
    header += column;
  }
  return header;
}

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
    fmt::print(file_, "{}\n", csv_header());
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
      const auto values = flight_column_values(s);
      fmt::print(file_, "{}", values[0]);
      for (std::size_t i = 1; i < values.size(); ++i) fmt::print(file_, ",{}", values[i]);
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

  make_scenario(options.scenario);  // an unknown scenario is reported first
  const FlightGains gains = parse_flight_gains(options.gains);
  std::unique_ptr<CsvTimeSeries> csv;
  if (!options.csv_path.empty()) csv = std::make_unique<CsvTimeSeries>(options.csv_path);
  nlohmann::ordered_json out =
      fly_scenario(options.scenario, gains, settings, [&](const FlightSample& sample) {
        if (csv) csv->write_row(sample);
      });
  if (csv) csv->commit();

  if (options.json) {
    out["version"] = git_revision();
    fmt::print("{}\n", out.dump());
    return 0;
  }
  if (options.csv_path == "-") return 0;  // stdout carries the CSV alone
  const double j = out["J"].get<double>();
  if (out["diverged"].get<bool>()) {
    fmt::print("{:<8} diverged at t = {:.3f} s of {} s: J = {:.6g}\n", options.scenario,
               out["t_fail"].get<double>(), out["T"].get<double>(), j);
  } else {
    const nlohmann::ordered_json& rmse = out["rmse"];
    fmt::print("{:<8} J = {:.6g}  (J_x {:.6g}, J_y {:.6g}, J_z {:.6g}, J_psi {:.6g})\n",
               options.scenario, j, rmse["x"].get<double>(), rmse["y"].get<double>(),
               rmse["z"].get<double>(), rmse["psi"].get<double>());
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
          csv_header() +
          " (_d raw reference, _f prefiltered, _c attitude command, u acting inputs, W rotor "
          "speeds, wind the air's velocity, _m the state the controller measured)");
  sim->callback([&action, options] { action = [options] { return run_simulate(*options); }; });
}

}  // namespace quadtune::cli
