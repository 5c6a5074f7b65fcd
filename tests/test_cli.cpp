// The `quadtune` command-line contract (docs/cli.md): JSON fields, CSV, exit statuses.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct CliResult {
  int status = -1;
  std::string out;
  std::string err;
};

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch_dir() {
  const fs::path dir =
      fs::temp_directory_path() / ("quadtune-cli-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// Runs `quadtune ARGS`, capturing stdout, stderr and the exit status.
CliResult run_cli(const std::string& args) {
  const fs::path dir = scratch_dir();
  const fs::path out = dir / "stdout", err = dir / "stderr";
  const std::string command =
      std::string(QUADTUNE_CLI) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int raw = std::system(command.c_str());
  CliResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

int line_count(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

TEST(Cli, SimulateJsonHasTheContractFields) {
  const CliResult r = run_cli("simulate --scenario step --gains paper --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("scenario"), "step");
  EXPECT_NEAR(j.at("J").get<double>(), 0.436295, 0.436295e-4);  // docs/model.md section 8
  for (const char* loop : {"x", "y", "z", "phi", "theta", "psi"})
    EXPECT_TRUE(j.at("rmse").at(loop).is_number()) << loop;
  EXPECT_NEAR(j["rmse"]["x"].get<double>(), 0.240679, 0.240679e-4);
  EXPECT_NEAR(j["rmse"]["psi"].get<double>(), 0.0015444, 0.0015444e-4);
  EXPECT_EQ(j.at("diverged"), false);
  EXPECT_TRUE(j.at("t_fail").is_null());
  EXPECT_EQ(j.at("steps"), 10000);
  // J is the sum of the x, y, z and psi terms.
  EXPECT_NEAR(j["J"].get<double>(),
              j["rmse"]["x"].get<double>() + j["rmse"]["y"].get<double>() +
                  j["rmse"]["z"].get<double>() + j["rmse"]["psi"].get<double>(),
              1e-15);
}

TEST(Cli, SimulateDtChangesTheStepCount) {
  const CliResult r = run_cli("simulate --scenario step --dt 0.002 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("steps"), 5000);
  EXPECT_NEAR(j.at("J").get<double>(), 0.436295, 1e-3);  // RK4 at 2 ms is still close
}

TEST(Cli, SimulateExplicitGainsEqualPaper) {
  const CliResult paper = run_cli("simulate --scenario helix --json");
  const CliResult explicit_gains = run_cli(
      "simulate --scenario helix --json --gains 22.14,1.27,10.82,24.53,1.01,12.49,7,0.2,2.16,"
      "5.06,6.07,0.8");
  ASSERT_EQ(paper.status, 0);
  ASSERT_EQ(explicit_gains.status, 0);
  EXPECT_EQ(nlohmann::json::parse(paper.out)["J"], nlohmann::json::parse(explicit_gains.out)["J"]);
}

TEST(Cli, SimulateDivergedRunReportsFailure) {
  const CliResult r = run_cli(
      "simulate --scenario step --json --set tilt_limit=1.5 --gains 40,10,20,40,10,20,"
      "40,10,0,5,6,0.8");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.at("diverged").get<bool>());  // undamped attitude loops, tilt limit near pi/2
  EXPECT_EQ(j.at("steps").get<double>() * 0.001, j.at("t_fail").get<double>());
  const double t_fail = j.at("t_fail").get<double>();
  EXPECT_GT(t_fail, 0.0);
  EXPECT_LE(t_fail, 10.0);
  EXPECT_DOUBLE_EQ(j.at("J").get<double>(), 1e3 + (10.0 - t_fail) / 10.0);
}

TEST(Cli, CsvHasStateReferencesAndInputs) {
  const fs::path csv = scratch_dir() / "step.csv";
  const CliResult r = run_cli("simulate --scenario step --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  for (const char* column : {"t", "x", "y", "z", "phi", "theta", "psi", "x_d", "x_f", "psi_f",
                             "phi_c", "theta_c", "u1", "u2", "u3", "u4"})
    EXPECT_NE(("," + header + ",").find(std::string(",") + column + ","), std::string::npos)
        << column;
  int rows = 0;
  std::string line, last;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, 10001);  // t = 0 and every one of the 10,000 steps
  EXPECT_EQ(last.substr(0, last.find(',')), "10");
  // No temporary file is left beside it.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(csv.parent_path()))
    files += entry.path().filename().string().rfind("step.csv", 0) == 0;
  EXPECT_EQ(files, 1);
}

TEST(Cli, HelpExitsZero) {
  for (const char* args : {"--help", "simulate --help", "list --help"}) {
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.status, 0) << args;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << args;
  }
  const CliResult r = run_cli("simulate --help");
  EXPECT_NE(r.out.find("--scenario"), std::string::npos);
  EXPECT_NE(r.out.find("--csv"), std::string::npos);
}

TEST(Cli, ListShowsProblemsAndScenariosOneLineEach) {
  const CliResult r = run_cli("list");
  ASSERT_EQ(r.status, 0);
  for (const char* name : {"step ", "step18", "loop:position", "loop:altitude", "loop:attitude",
                           "loop:yaw", "figure8", "helix", "square", "tilt_limit"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
}

TEST(Cli, TuneJsonIsTheResultRecord) {
  const CliResult r =
      run_cli("tune --optimizer random --problem sphere:4 --budget 120 --seed 9 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* field :
       {"optimizer", "options", "problem", "seed", "budget", "evaluations", "gradient_evaluations",
        "best_f", "best_x", "termination", "wall_s", "history", "version", "host"})
    EXPECT_TRUE(j.contains(field)) << field;
  EXPECT_EQ(j["optimizer"], "random");
  EXPECT_EQ(j["seed"], 9);
  EXPECT_EQ(j["budget"], 120);
  EXPECT_EQ(j["evaluations"], 120);
  EXPECT_EQ(j["termination"], "budget_exhausted");
  EXPECT_EQ(j["best_x"].size(), 4u);
  EXPECT_EQ(j["options"]["batch_size"], 50);
  EXPECT_EQ(j["history"].back()[1], j["best_f"]);
  EXPECT_FALSE(j.contains("generalisation"));  // test functions have no scenarios
}

TEST(Cli, TuneIsReproducibleAndHonoursOptions) {
  const std::string args = "tune --optimizer random --problem rastrigin:3 --budget 90 --json";
  const nlohmann::json a = nlohmann::json::parse(run_cli(args + " --seed 4").out);
  const nlohmann::json b = nlohmann::json::parse(run_cli(args + " --seed 4").out);
  const nlohmann::json c = nlohmann::json::parse(run_cli(args + " --seed 5").out);
  EXPECT_EQ(a["best_x"], b["best_x"]);
  EXPECT_EQ(a["history"], b["history"]);
  EXPECT_NE(a["best_x"], c["best_x"]);
  const nlohmann::json d =
      nlohmann::json::parse(run_cli(args + " --seed 4 --option random.batch_size=30").out);
  EXPECT_EQ(d["options"]["batch_size"], 30);
  EXPECT_EQ(d["generations"], 3);
}

TEST(Cli, TuneOnTheQuadrotorReportsGeneralisation) {
  const CliResult r =
      run_cli("tune --optimizer random --problem loop:yaw --budget 8 --seed 1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("generalisation"));
  for (const char* scenario : {"figure8", "helix", "square"})
    EXPECT_TRUE(j["generalisation"][scenario].is_number()) << scenario;
  ASSERT_EQ(j["best_gains"].size(), 12u);
  // The per-loop problem tunes the yaw triple only; the other gains stay at the paper's.
  EXPECT_EQ(j["best_gains"][0], 22.14);
  EXPECT_EQ(j["best_gains"][9], j["best_x"][0]);
}

// docs/model.md section 9: the paper's gains with lagged, saturated rotors at 500 Hz (the README's
// example), noise and turbulence.
constexpr const char* kRealism =
    "--set motor_tau=0.025 --set control_rate=500 --set control_delay=0.002 "
    "--set noise_angle=1e-3 --set drag=0.15 --set wind_speed=3 --set turbulence=light";

TEST(Cli, SimulateJsonHasTheFlightMetrics) {
  const CliResult r = run_cli("simulate --scenario step --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json m = nlohmann::json::parse(r.out).at("metrics");
  EXPECT_GT(m.at("effort").get<double>(), 0.0);
  EXPECT_EQ(m.at("saturation").get<double>(), 0.0);  // the paper's gains stay within W_max
  for (const char* channel : {"x", "y", "z", "psi"}) {
    // The prefiltered step is reached: a rise time between that of the prefilter alone
    // (0.65 s from 10 % to 90 %) and the run, and a settling time before the end.
    const double rise = m.at("rise_time").at(channel).get<double>();
    EXPECT_GT(rise, 0.3) << channel;
    EXPECT_LT(rise, 10.0) << channel;
    EXPECT_GE(m.at("overshoot_percent").at(channel).get<double>(), 0.0) << channel;
    EXPECT_GT(m.at("settling_time").at(channel).get<double>(), rise) << channel;
  }
  // Away from `step` there is no step response.
  const CliResult helix = run_cli("simulate --scenario helix --json");
  ASSERT_EQ(helix.status, 0) << helix.err;
  const nlohmann::json hm = nlohmann::json::parse(helix.out).at("metrics");
  EXPECT_TRUE(hm.contains("effort"));
  EXPECT_FALSE(hm.contains("rise_time"));
}

TEST(Cli, RealismIsReproducibleAcrossProcessesAndSeedsDiffer) {
  const std::string base = std::string("simulate --scenario step --json ") + kRealism;
  const CliResult a = run_cli(base), b = run_cli(base);
  const CliResult other = run_cli(base + " --set disturbance_seed=2");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(other.status, 0) << other.err;
  const nlohmann::json ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_FALSE(ja.at("diverged").get<bool>());
  EXPECT_EQ(ja.at("J"), jb.at("J"));
  EXPECT_NE(ja.at("J"), nlohmann::json::parse(other.out).at("J"));
  EXPECT_NE(ja.at("J").get<double>(), 0.436295);
  // The tuning path (batches of random search) gives the same record in two processes.
  const std::string tune =
      std::string("tune --optimizer random --problem step --budget 12 --json ") + kRealism;
  const CliResult t1 = run_cli(tune), t2 = run_cli(tune);
  ASSERT_EQ(t1.status, 0) << t1.err;
  EXPECT_EQ(nlohmann::json::parse(t1.out).at("best_f"), nlohmann::json::parse(t2.out).at("best_f"));
}

TEST(Cli, CsvHasRotorSpeedsWindAndMeasuredStates) {
  const fs::path csv = scratch_dir() / "realism.csv";
  const CliResult r = run_cli("simulate --scenario step --csv " + csv.string() + " " + kRealism);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(csv);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  const char* added[] = {"W1",     "W2",         "W3",           "W4",        "wind_x",
                         "wind_y", "wind_z",     "x_m",          "y_m",       "z_m",
                         "vx_m",   "vy_m",       "vz_m",         "phi_m",     "theta_m",
                         "psi_m",  "phi_rate_m", "theta_rate_m", "psi_rate_m"};
  for (const char* column : added)
    EXPECT_NE(("," + header + ",").find(std::string(",") + column + ","), std::string::npos)
        << column;
  // The lagged rotors start at the hover speed, 213.4 rad/s.
  std::vector<std::string> names, values;
  for (std::stringstream h(header), v(first);;) {
    std::string name, value;
    if (!std::getline(h, name, ',') || !std::getline(v, value, ',')) break;
    names.push_back(name);
    values.push_back(value);
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] != "W1") continue;
    EXPECT_NEAR(std::stod(values[i]), 213.4, 0.05);
  }
}

TEST(Cli, ListShowsTheRealismSettingsWithDefaults) {
  const CliResult r = run_cli("list");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name :
       {"motor_tau", "control_rate", "control_delay", "noise_position", "noise_velocity",
        "noise_angle", "noise_rate", "disturbance_seed", "drag", "wind_speed", "wind_direction",
        "turbulence", "mass_scale", "Ixx_scale", "Iyy_scale", "Izz_scale", "thrust_scale",
        "torque_scale", "effort_weight"})
    EXPECT_NE(r.out.find(std::string("  ") + name + " "), std::string::npos) << name;
  EXPECT_NE(r.out.find("\"none\""), std::string::npos);
  EXPECT_NE(r.out.find("ideal, saturated or lagged"), std::string::npos);
}

// The paper's gains in the 18-gain layout (step18's): one triple per loop, x y z phi theta psi.
constexpr const char* kPaper18 =
    "22.14,1.27,10.82,22.14,1.27,10.82,24.53,1.01,12.49,7,0.2,2.16,7,0.2,2.16,5.06,6.07,0.8";

TEST(Cli, SimulateTakesEighteenGainsInStep18sLayout) {
  const CliResult paper = run_cli("simulate --scenario step --json");
  const CliResult eighteen =
      run_cli(std::string("simulate --scenario step --json --gains ") + kPaper18);
  ASSERT_EQ(paper.status, 0) << paper.err;
  ASSERT_EQ(eighteen.status, 0) << eighteen.err;
  const nlohmann::json p = nlohmann::json::parse(paper.out),
                       e = nlohmann::json::parse(eighteen.out);
  EXPECT_EQ(e.at("J"), p.at("J"));  // the same flight
  EXPECT_EQ(e.at("gains").size(), 18u);
  EXPECT_EQ(e.at("gains")[3], 22.14);
  // y's own Kp: only in the 18-gain layout can it differ from x's, and then J does.
  const CliResult apart = run_cli(
      "simulate --scenario step --json --gains 22.14,1.27,10.82,15,1.27,10.82,24.53,1.01,12.49,7,"
      "0.2,2.16,7,0.2,2.16,5.06,6.07,0.8");
  ASSERT_EQ(apart.status, 0) << apart.err;
  const double j_apart = nlohmann::json::parse(apart.out).at("J").get<double>();
  EXPECT_NE(j_apart, p.at("J").get<double>());
  const CliResult both = run_cli(
      "simulate --scenario step --json --gains 15,1.27,10.82,24.53,1.01,12.49,7,0.2,2.16,5.06,"
      "6.07,0.8");
  EXPECT_NE(j_apart, nlohmann::json::parse(both.out).at("J").get<double>());
}

// step18's tuned gains, flown by simulate, give the J that the run found for them.
TEST(Cli, SimulateFliesStep18sTunedGains) {
  const CliResult tuned =
      run_cli("tune --optimizer random --problem step18 --budget 3 --seed 2 --json");
  ASSERT_EQ(tuned.status, 0) << tuned.err;
  const nlohmann::json record = nlohmann::json::parse(tuned.out);
  ASSERT_EQ(record.at("best_gains").size(), 18u);
  std::string gains;
  for (const nlohmann::json& g : record.at("best_gains")) {
    if (!gains.empty()) gains += ',';
    gains += g.dump();
  }
  const CliResult flown = run_cli("simulate --scenario step --json --gains=" + gains);
  ASSERT_EQ(flown.status, 0) << flown.err;
  const double best_f = record.at("best_f").get<double>();
  EXPECT_NEAR(nlohmann::json::parse(flown.out).at("J").get<double>(), best_f, 1e-9 * best_f);
}

TEST(Cli, CsvDashWritesTheCsvToStdoutAlone) {
  const fs::path csv = scratch_dir() / "dash.csv";
  const CliResult file = run_cli("simulate --scenario step --csv " + csv.string() + " " + kRealism);
  const CliResult dash = run_cli(std::string("simulate --scenario step --csv - ") + kRealism);
  ASSERT_EQ(file.status, 0) << file.err;
  ASSERT_EQ(dash.status, 0) << dash.err;
  EXPECT_TRUE(dash.err.empty()) << dash.err;
  EXPECT_EQ(dash.out, read_file(csv));     // no summary line among the rows
  EXPECT_EQ(line_count(dash.out), 10002);  // the header, t = 0 and the 10,000 steps
  EXPECT_FALSE(fs::exists("-"));
  EXPECT_FALSE(fs::exists(fs::current_path() / "-"));
}

TEST(Cli, VersionPrintsTheVersionAndTheGitRevision) {
  const CliResult r = run_cli("--version");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(line_count(r.out), 1) << r.out;
  const CliResult sim = run_cli("simulate --scenario step --json");
  const std::string revision = nlohmann::json::parse(sim.out).at("version");
  EXPECT_EQ(r.out.rfind("quadtune ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find(" (git " + revision + ")\n"), std::string::npos) << r.out;
  EXPECT_NE(run_cli("--help").out.find("--version"), std::string::npos);
}

struct BadInput {
  const char* what;
  const char* args;
  const char* message;  // a fragment the one-line message must contain
};

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, ExitsTwoWithOneLine) {
  const BadInput& bad = GetParam();
  const CliResult r = run_cli(bad.args);
  EXPECT_EQ(r.status, 2) << bad.args;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(bad.message), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

const BadInput kBadInputs[] = {
    {"unknown_scenario", "simulate --scenario moon", "unknown scenario 'moon'"},
    {"too_few_gains", "simulate --scenario step --gains 1,2,3", "expected 12"},
    {"too_many_gains", "simulate --scenario step --gains 1,2,3,4,5,6,7,8,9,10,11,12,13",
     "expected 12"},
    {"not_a_number", "simulate --scenario step --gains 1,2,3,4,5,6,7,8,9,10,11,abc",
     "not a number"},
    {"nan_gain", "simulate --scenario step --gains 1,2,3,4,5,6,7,8,9,10,11,nan", "finite"},
    {"infinite_gain", "simulate --scenario step --gains 1,2,3,4,5,6,7,8,9,10,inf,1", "finite"},
    {"negative_dt", "simulate --scenario step --dt -0.001", "dt"},
    {"zero_dt", "simulate --scenario step --dt 0", "dt"},
    {"non_number_dt", "simulate --scenario step --dt fast", "dt"},
    {"unwritable_csv", "simulate --scenario step --csv /nonexistent-dir/x.csv", "cannot write"},
    {"unknown_setting", "simulate --scenario step --set warp=9", "unknown setting 'warp'"},
    {"missing_scenario", "simulate", "--scenario"},
    {"unknown_subcommand", "fly", "fly"},
    {"unknown_option", "simulate --scenario step --turbo", "--turbo"},
    {"unknown_optimizer", "tune --optimizer simplex --problem sphere:2", "unknown optimizer"},
    {"unknown_optimizer_option", "tune --optimizer random --option random.speed=2",
     "unknown option 'speed'"},
    {"bad_optimizer_option", "tune --optimizer random --option random.batch_size=lots",
     "batch_size"},
    {"invalid_optimizer_option", "tune --optimizer random --option random.batch_size=0",
     "batch_size"},
    {"option_for_another_optimizer", "tune --optimizer random --option pso.population=3",
     "is for pso"},
    {"zero_budget", "tune --optimizer random --budget 0", "--budget"},
    {"negative_budget", "tune --optimizer random --budget -5", "--budget"},
    {"non_number_budget", "tune --optimizer random --budget many", "--budget"},
    {"negative_seed", "tune --optimizer random --seed -1", "--seed"},
    {"non_number_seed", "tune --optimizer random --seed 1.5", "--seed"},
    {"unknown_problem", "tune --optimizer random --problem hover", "unknown problem 'hover'"},
    {"bad_dimension", "tune --optimizer random --problem sphere:0", "dimension"},
    {"missing_optimizer", "tune --problem sphere:2", "--optimizer"},
    // docs/model.md section 9
    {"control_rate_not_whole_steps", "simulate --scenario step --set control_rate=300",
     "control_rate"},
    {"control_delay_not_whole_steps",
     "simulate --scenario step --set control_rate=500 --set control_delay=0.0025", "control_delay"},
    {"control_rate_not_whole_steps_of_dt",
     "simulate --scenario step --set control_rate=500 --dt 0.0008", "control_rate"},
    {"control_delay_without_rate", "simulate --scenario step --set control_delay=0.004",
     "needs a control_rate"},
    {"negative_motor_tau", "simulate --scenario step --set motor_tau=-0.01",
     "motor_tau must not be negative"},
    {"motor_tau_below_dt", "simulate --scenario step --set motor_tau=0.0005", "below dt"},
    {"lagged_without_motor_tau", "simulate --scenario step --set rotor_model=lagged",
     "needs motor_tau > 0"},
    {"negative_drag", "simulate --scenario step --set drag=-0.1", "drag must not be negative"},
    {"negative_noise", "simulate --scenario step --set noise_angle=-1e-3",
     "noise_angle must not be negative"},
    {"zero_scale", "simulate --scenario step --set mass_scale=0", "mass_scale must be positive"},
    {"negative_scale", "simulate --scenario step --set thrust_scale=-1",
     "thrust_scale must be positive"},
    {"unknown_turbulence", "simulate --scenario step --set turbulence=severe",
     "turbulence must be none, light or moderate"},
    {"bad_disturbance_seed", "simulate --scenario step --set disturbance_seed=-3",
     "disturbance_seed"},
    // A huge but finite gravity overflowed the squared errors: J = inf without a divergence.
    {"gravity_out_of_range", "simulate --scenario step --set gravity=1e300",
     "gravity must be a number in (0, 100]"},
    {"zero_mass", "simulate --scenario step --set mass=0", "mass must be a number in (0, 10000]"},
    {"dt_too_small_for_memory", "simulate --scenario step --dt 1e-300", "fits in memory"},
    {"dt_subnormal", "simulate --scenario step --dt 1e-320", "fits in memory"},
    {"tune_control_rate_not_whole_steps",
     "tune --optimizer random --problem step --budget 1 --set control_rate=300", "control_rate"},
    // A flag, command or setting misspelt: the nearest one.
    {"misspelt_flag", "tune --optimzer random",
     "unknown flag --optimzer for quadtune tune (did you mean --optimizer?) (see quadtune tune "
     "--help)"},
    {"misspelt_flag_after_values", "simulate --scenario step --gains=paper --sett mass=0.7",
     "unknown flag --sett for quadtune simulate (did you mean --set?)"},
    {"misspelt_flag_with_equals", "simulate --scenario step --gain=paper",
     "unknown flag --gain for quadtune simulate (did you mean --gains?)"},
    {"misspelt_tool_flag", "--verison",
     "unknown flag --verison for quadtune (did you mean --version?)"},
    {"misspelt_command", "tun --optimizer random", "unknown command 'tun' (did you mean tune?)"},
    {"misspelt_setting", "simulate --scenario step --set motor_ta=0.02",
     "unknown setting 'motor_ta' (did you mean motor_tau?)"},
    // A setting the problem would ignore.
    {"setting_of_a_test_function",
     "tune --optimizer random --problem sphere:3 --set motor_tau=0.02",
     "--set motor_tau: problem sphere:3 is a test function, which uses no model setting"},
    {"setting_drawn_by_the_variants",
     "tune --optimizer random --problem robust:step --budget 1 --set mass=0.7 --set wind_speed=2",
     "--set wind_speed: problem robust:step would ignore it, since each of its variants sets "
     "wind_speed itself"},
    {"wind_without_drag", "simulate --scenario step --set wind_speed=3",
     "wind_speed has no effect without drag"},
    // A value in the wrong unit.
    {"motor_tau_in_ms", "simulate --scenario step --set motor_tau=25",
     "setting motor_tau must be a number in [0, 1] s, got 25: its unit is seconds (25 ms would be "
     "0.025 s)"},
    {"tune_motor_tau_in_ms", "tune --optimizer random --problem step --set motor_tau=25",
     "its unit is seconds"},
    // Flags that contradict or repeat each other.
    {"dt_twice", "simulate --scenario step --set dt=0.002 --dt 0.001",
     "--dt 0.001 and --set dt=0.002 both set the step: give one"},
    {"repeated_setting", "simulate --scenario step --set mass=0.7 --set mass=0.8",
     "--set mass is given twice ('mass=0.7' and 'mass=0.8'): give it once"},
    {"repeated_tune_setting", "tune --optimizer random --set drag=0.1 --set drag=0.1",
     "--set drag is given twice"},
    {"repeated_option",
     "tune --optimizer pso --problem sphere:2 --option pso.population=4 --option pso.population=5",
     "--option pso.population is given twice ('pso.population=4' and 'pso.population=5')"},
    {"repeated_flag", "tune --optimizer random --problem sphere:2 --budget 5 --budget 6",
     "quadtune: --budget is given twice to quadtune tune: give it once"},
    {"repeated_scenario", "simulate --scenario step --scenario=helix",
     "--scenario is given twice to quadtune simulate"},
    {"csv_and_json_on_stdout", "simulate --scenario step --csv - --json",
     "--json and --csv - both write to stdout"},
    {"nineteen_gains",
     "simulate --scenario step --gains 1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19",
     "expected 12 comma-separated gains (Kp Ki Kd for xy, z, phitheta, psi), 18 (Kp Ki Kd for x, "
     "y, z, phi, theta, psi: step18's layout) or 'paper', got 19"},
    {"eighteen_with_a_word",
     "simulate --scenario step --gains 1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,x",
     "gain 18 is not a number: 'x'"},
#ifdef QUADTUNE_HAVE_NLOPT
    {"unknown_nlopt_algorithm", "tune --optimizer nlopt:LN_BOBYQ --problem sphere:2",
     "unknown NLopt algorithm 'LN_BOBYQ' (valid: "},
    {"nlopt_without_local", "tune --optimizer nlopt:G_MLSL --problem sphere:2",
     "needs a local optimizer"},
    {"invalid_nlopt_option",
     "tune --optimizer nlopt:LN_BOBYQA --problem sphere:2 --option nlopt:LN_BOBYQA.start=middle",
     "start must be centre or random"},
#ifndef QUADTUNE_HAVE_CERES  // without Ceres the quadrotor problems have no gradient
    {"nlopt_gradient_missing", "tune --optimizer nlopt:LD_LBFGS --problem step --budget 10",
     "needs the objective's gradient"},
#endif
#endif
#ifdef QUADTUNE_HAVE_PAGMO
    {"unknown_pagmo_algorithm", "tune --optimizer pagmo:maco --problem sphere:2",
     "unknown pagmo algorithm (valid: cmaes, xnes, de"},
    {"invalid_pagmo_option", "tune --optimizer pagmo:de --problem sphere:2 --option pagmo:de.F=1.5",
     "pagmo:de: F must lie in [0, 1]"},
    {"pagmo_option_of_another_member",
     "tune --optimizer pagmo:de --problem sphere:2 --option pagmo:de.omega=0.5",
     "unknown option 'omega'"},
    {"pagmo_population_too_small",
     "tune --optimizer pagmo:gaco --problem sphere:2 --option pagmo:gaco.population=10",
     "at least ker = 63"},
#endif
};

INSTANTIATE_TEST_SUITE_P(All, CliBadInput, ::testing::ValuesIn(kBadInputs),
                         [](const auto& info) { return std::string(info.param.what); });

}  // namespace
