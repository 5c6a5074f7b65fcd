// The flight realism of docs/model.md section 9 (plant/flight_loop.h): at the defaults the flight
// loop is the idealised loop bit for bit; each mechanism alone against an analytic or limiting
// case; the tabulated noise and turbulence against their stated statistics; common random numbers
// on the scalar and batch paths and across threads; batch against scalar under realism; and one
// derivative through the sampled controller against finite differences.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "quadtune/campaign/tuning_run.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/plant/flight_batch_simulator.h"
#include "quadtune/plant/turbulence.h"
#include "quadtune/problems/fitness.h"
#include "quadtune/problems/flight_conditions.h"
#include "quadtune/problems/flight_recording.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/problems/quadrotor_batch.h"
#include "quadtune/problems/quadrotor_simulation.h"
#include "tests/flight_checks.h"
#ifdef QUADTUNE_HAVE_CERES
#include "quadtune/problems/quadrotor_derivatives.h"
#endif

namespace quadtune {
namespace {

ModelSettings with(std::initializer_list<const char*> assignments) {
  ModelSettings s;
  for (const char* a : assignments) apply_setting_assignment(s, a);
  EXPECT_EQ(validate(s), "");
  return s;
}

// Every section-9 setting on (as quadtune-bench's realism benchmarks).
ModelSettings full_realism(std::uint64_t seed = 1) {
  ModelSettings s = with({"motor_tau=0.025", "control_rate=500", "control_delay=0.004",
                          "noise_position=5e-3", "noise_velocity=1e-2", "noise_angle=1e-3",
                          "noise_rate=1e-2", "drag=0.15", "wind_speed=3", "wind_direction=0.5",
                          "turbulence=light", "mass_scale=1.1", "Ixx_scale=0.9", "Iyy_scale=1.1",
                          "Izz_scale=1.05", "thrust_scale=0.95", "torque_scale=1.05"});
  s.plant.realism.disturbance_seed = seed;
  return s;
}

LoopGains<double> paper_loop_gains() {
  return expand_gains(GainLayout::kShared12, std::span<const double>(kPaperGains));
}

double joint_j(const ModelSettings& s, const SimulationResult<double>& run) {
  return fitness(run, kJointFitnessLoops, s.divergence_penalty, s.effort_weight);
}

double paper_j(const ModelSettings& s, const std::string& scenario = "step") {
  const ReferenceTable table(make_scenario(scenario), s.plant.prefilter, s.plant.dt);
  return joint_j(s, simulate_quadrotor(s, table, paper_loop_gains()));
}

// At the defaults, the flight loop computes exactly what the idealised loop does.
TEST(Realism, DefaultFlightLoopIsTheIdealisedLoopBitForBit) {
  for (const char* model : {"ideal", "saturated"}) {
    for (const char* scenario : {"step", "helix"}) {
      const ModelSettings s = with({(std::string("rotor_model=") + model).c_str()});
      ASSERT_FALSE(needs_flight_loop(s));
      const ReferenceTable table(make_scenario(scenario), s.plant.prefilter, s.plant.dt);
      const SimulationResult<double> ideal = simulate_quadrotor(s, table, paper_loop_gains());
      const SimulationResult<double> flight = simulate_flight(s, table, paper_loop_gains());
      ASSERT_EQ(flight.rmse.size(), ideal.rmse.size());
      for (std::size_t i = 0; i < ideal.rmse.size(); ++i)
        EXPECT_EQ(flight.rmse[i], ideal.rmse[i]) << model << " " << scenario << " loop " << i;
      EXPECT_EQ(flight.steps, ideal.steps);
      EXPECT_TRUE(flight.has_flight_metrics);
    }
  }
}

// docs/model.md section 9.6 by hand on `step` at the paper's gains: the effort is RMS of (W - W_h)
// / W_h and the saturation the share of samples with a commanded W^2 outside [0, W_max^2].
TEST(Realism, EffortAndSaturationFromTheRecordedSpeeds) {
  const ModelSettings s;
  const ReferenceTable table(make_scenario("step"), s.plant.prefilter, s.plant.dt);
  const double hover = hover_rotor_speed(s.plant.parameters);
  EXPECT_NEAR(hover, 213.4, 0.05);
  double squares = 0.0;
  long samples = 0;
  const SimulationResult<double> run =
      simulate_recorded(s, table, paper_loop_gains(), [&](const FlightSample& f) {
        if (f.t == 0.0) return;
        for (double w : f.rotor_speeds) squares += (w - hover) * (w - hover) / (hover * hover);
        ++samples;
      });
  ASSERT_EQ(samples, 10000);
  EXPECT_NEAR(run.effort, std::sqrt(squares / (4.0 * samples)), 1e-12);
  EXPECT_GT(run.effort, 0.0);
  // The paper's gains never ask the rotors for more than they give on `step`; stiffer gains do,
  // at the start of the climb.
  EXPECT_EQ(run.saturation, 0.0);
  const std::vector<double> stiff = {40, 1, 20, 40, 1, 20, 20, 1, 5, 10, 1, 2};
  const SimulationResult<double> stiff_run = simulate_flight(
      s, table, expand_gains(GainLayout::kShared12, std::span<const double>(stiff)));
  ASSERT_FALSE(stiff_run.diverged);
  EXPECT_GT(stiff_run.saturation, 0.0);
  EXPECT_LT(stiff_run.saturation, 0.01);
}

// 9.1: as motor_tau shrinks, lagged rotors approach the saturated model.
TEST(Realism, SmallMotorTauApproachesSaturated) {
  const double saturated = paper_j(with({"rotor_model=saturated"}));
  double previous = INFINITY;
  for (const char* tau : {"motor_tau=0.02", "motor_tau=0.005", "motor_tau=0.001"}) {
    const double gap = std::abs(paper_j(with({tau})) - saturated);
    EXPECT_LT(gap, previous) << tau;
    previous = gap;
  }
  EXPECT_LT(previous, 0.01 * saturated);
  // rotor_model=lagged says the same as motor_tau alone.
  EXPECT_EQ(paper_j(with({"rotor_model=lagged", "motor_tau=0.005"})),
            paper_j(with({"motor_tau=0.005"})));
}

// The plant state at every node of a flight under zero gains: the controller holds u = (m g, 0,
// 0, 0), so only the disturbances move the vehicle.
std::vector<FlightSample> zero_gain_flight(const ModelSettings& s) {
  const ReferenceTable table(make_scenario("step"), s.plant.prefilter, s.plant.dt);
  LoopGains<double> zero;
  for (PidGains<double>& g : zero) g = {0.0, 0.0, 0.0};
  std::vector<FlightSample> samples;
  simulate_recorded(s, table, zero, [&](const FlightSample& f) { samples.push_back(f); });
  return samples;
}

// 9.4: a constant wind with drag and no control gives v = v_w (1 - e^{-c t/m}) and
// x = v_w (t - m/c (1 - e^{-c t/m})) per horizontal axis, no climb.
TEST(Realism, ConstantWindWithDragGivesTheAnalyticDrift) {
  const ModelSettings s = with({"drag=0.15", "wind_speed=3", "wind_direction=1.0471975511965976"});
  const double m = s.plant.parameters.mass, c = 0.15;
  const double wx = 3.0 * std::cos(std::numbers::pi / 3), wy = 3.0 * std::sin(std::numbers::pi / 3);
  for (const FlightSample& f : zero_gain_flight(s)) {
    const double decay = std::exp(-c * f.t / m);
    const double drift = f.t - m / c * (1.0 - decay);
    EXPECT_NEAR(f.state[kVx], wx * (1.0 - decay), 1e-10) << f.t;
    EXPECT_NEAR(f.state[kVy], wy * (1.0 - decay), 1e-10) << f.t;
    EXPECT_NEAR(f.state[kX], wx * drift, 1e-10) << f.t;
    EXPECT_NEAR(f.state[kY], wy * drift, 1e-10) << f.t;
    EXPECT_NEAR(f.state[kZ], 0.0, 1e-10);
    EXPECT_EQ(f.wind[0], wx);
  }
}

// 9.5: the controller's gravity compensation keeps the nominal mass, so a heavier plant sinks at
// g (1/mass_scale - 1), and weaker rotors at g (thrust_scale - 1).
TEST(Realism, ModelErrorGivesTheAnalyticSink) {
  const double g = 9.81;
  for (const auto& [setting, acceleration] : {std::pair{"mass_scale=1.25", g * (1.0 / 1.25 - 1.0)},
                                              std::pair{"thrust_scale=0.9", g * (0.9 - 1.0)}}) {
    for (const FlightSample& f : zero_gain_flight(with({setting})))
      EXPECT_NEAR(f.state[kZ], 0.5 * acceleration * f.t * f.t, 1e-9) << setting << " " << f.t;
  }
}

// 9.2: a controller sampled at every dt step, without delay, holds each command over one step:
// close to the continuous controller, and further off the slower it samples or the later it acts.
TEST(Realism, SampledControllerAtEveryStepIsCloseToContinuous) {
  const double continuous = paper_j(ModelSettings{});
  const double every_step = paper_j(with({"control_rate=1000"}));
  const double slower = paper_j(with({"control_rate=100"}));
  const double delayed = paper_j(with({"control_rate=1000", "control_delay=0.005"}));
  EXPECT_LT(std::abs(every_step - continuous), 0.01 * continuous);
  EXPECT_GT(std::abs(slower - continuous), std::abs(every_step - continuous));
  EXPECT_GT(std::abs(delayed - continuous), std::abs(every_step - continuous));
}

// 9.2: a delay longer than the flight leaves the hover command acting throughout, and queues no
// command that would never take effect.
TEST(Realism, DelayBeyondTheFlightHoldsTheHoverCommand) {
  // Beyond what `--set` takes (control_delay at most 1 s), so set directly.
  const auto delayed_by = [](double seconds) {
    ModelSettings s = with({"control_rate=500"});
    s.plant.realism.control_delay = seconds;
    return s;
  };
  const double long_delay = paper_j(delayed_by(20));
  EXPECT_EQ(long_delay, paper_j(delayed_by(1000)));
  // Hovering at the origin, J is the RMS of the filtered references alone.
  const ModelSettings s;
  const ReferenceTable table(make_scenario("step"), s.plant.prefilter, s.plant.dt);
  double j = 0.0;
  for (int c : {0, 1, 2, 3}) {
    double squares = 0.0;
    for (long n = 1; n <= table.steps(); ++n)
      squares += table.node(n).value[c] * table.node(n).value[c];
    j += std::sqrt(squares / static_cast<double>(table.steps()));
  }
  EXPECT_NEAR(long_delay, j, 1e-12 * j);
}

// Sample standard deviation and lag-`lag` autocorrelation of a series.
std::pair<double, double> std_and_correlation(const std::vector<double>& v, std::size_t lag) {
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double var = 0.0, cov = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    var += (v[i] - mean) * (v[i] - mean);
    if (i + lag < v.size()) cov += (v[i] - mean) * (v[i + lag] - mean);
  }
  return {std::sqrt(var / static_cast<double>(v.size())), cov / var};
}

// 9.3: the controller reads x + n with n ~ N(0, sigma^2) per channel, uncorrelated from step to
// step; the fitness and the plant keep the true state.
TEST(Realism, NoiseHasTheStatedStdAndNoStepToStepCorrelation) {
  const ModelSettings s = with({"noise_position=5e-3", "noise_velocity=1e-2", "noise_angle=1e-3",
                                "noise_rate=2e-2", "disturbance_seed=7"});
  const ReferenceTable table(make_scenario("square"), s.plant.prefilter, s.plant.dt);
  std::vector<std::vector<double>> noise(kPlantStateSize);
  simulate_recorded(s, table, paper_loop_gains(), [&](const FlightSample& f) {
    for (int i = 0; i < kPlantStateSize; ++i) noise[i].push_back(f.measured[i] - f.state[i]);
  });
  const double sigma[] = {5e-3, 5e-3, 5e-3, 1e-2, 1e-2, 1e-2, 1e-3, 1e-3, 1e-3, 2e-2, 2e-2, 2e-2};
  for (int i = 0; i < kPlantStateSize; ++i) {
    ASSERT_EQ(noise[i].size(), 80001u);
    const auto [sd, r1] = std_and_correlation(noise[i], 1);
    EXPECT_NEAR(sd, sigma[i], 0.02 * sigma[i]) << "channel " << i;
    EXPECT_LT(std::abs(r1), 0.015) << "channel " << i;  // 4 standard errors at n = 80001
  }
  // Channels are independent of each other too.
  double c = 0.0;
  for (std::size_t k = 0; k < noise[0].size(); ++k) c += noise[0][k] * noise[1][k];
  EXPECT_LT(std::abs(c / static_cast<double>(noise[0].size())) / (5e-3 * 5e-3), 0.015);
}

// 9.4: over a long run each turbulence component has the level's standard deviation, and its
// autocorrelation at a lag of tau = L / V is the Dryden one: e^-1 for u, (1 - 1/2) e^-1 for v
// and w (R(s) = sigma^2 (1 - s / (2 tau)) e^{-s / tau}).
TEST(Realism, TurbulenceHasTheDrydenStdAndCorrelationTime) {
  ModelSettings s = with({"drag=0.15", "wind_speed=10", "turbulence=moderate", "dt=0.01"});
  const long steps = 1'000'000;  // 10,000 s: over 4000 tau_u
  const DisturbanceTable table = make_disturbance_table(s.plant, steps);
  ASSERT_EQ(table.wind.size(), 3u * (steps + 1));
  std::vector<double> u, v, w;
  for (long n = 0; n <= steps; ++n) {
    u.push_back(table.wind[3 * n] - 10.0);  // the mean wind blows along x
    v.push_back(table.wind[3 * n + 1]);
    w.push_back(table.wind[3 * n + 2]);
  }
  const DrydenLevel level = dryden_level(Turbulence::kModerate);
  const double tau_u = level.length_horizontal / 10.0, tau_w = level.length_vertical / 10.0;
  const auto lag = [&](double tau) { return static_cast<std::size_t>(std::lround(tau / 0.01)); };
  const auto [su, ru] = std_and_correlation(u, lag(tau_u));
  const auto [sv, rv] = std_and_correlation(v, lag(tau_u));
  const auto [sw, rw] = std_and_correlation(w, lag(tau_w));
  EXPECT_NEAR(su, level.sigma_horizontal, 0.05 * level.sigma_horizontal);
  EXPECT_NEAR(sv, level.sigma_horizontal, 0.05 * level.sigma_horizontal);
  EXPECT_NEAR(sw, level.sigma_vertical, 0.05 * level.sigma_vertical);
  EXPECT_NEAR(ru, std::exp(-1.0), 0.05);
  EXPECT_NEAR(rv, 0.5 * std::exp(-1.0), 0.05);
  EXPECT_NEAR(rw, 0.5 * std::exp(-1.0), 0.03);
}

// The forming filters' exact discretisation: the covariance moments by series and closed form
// agree where both are accurate.
TEST(Realism, DrydenMomentsSeriesMatchesClosedForm) {
  for (int n = 0; n <= 2; ++n) {
    const double k = 0.999, t = 1.0;  // just inside the series' range
    const double e = std::exp(-k * t);
    const double closed[] = {(1 - e) / k, (1 - e * (1 + k * t)) / (k * k),
                             (2 - e * (2 + 2 * k * t + k * k * t * t)) / (k * k * k)};
    EXPECT_NEAR(DrydenSecondOrder::moment(n, k, t), closed[n], 1e-14) << n;
  }
}

// Common random numbers: the same seed gives the same J on the scalar and the batch path, and on
// two threads; another seed another J.
TEST(Realism, SameSeedSameJOnEveryPathAndThread) {
  const auto problem = std::make_shared<const QuadrotorTuningProblem>(
      make_quadrotor_problem("step", full_realism()));
  const std::vector<double> x = problem->paper_point();
  const double scalar = (*problem)(x);
  ASSERT_LT(scalar, 1000.0);
  const Problem generic = as_generic_problem(problem);
  std::vector<double> points;
  for (int i = 0; i < 3; ++i) points.insert(points.end(), x.begin(), x.end());
  std::vector<double> batch(3);
  generic.batch_objective(PointSet{points, x.size()}, batch);
  for (double b : batch) EXPECT_NEAR(b, scalar, 1e-12 * scalar);
  double on_thread[2] = {0.0, 0.0};
  std::thread a([&] { on_thread[0] = make_quadrotor_problem("step", full_realism())(x); });
  std::thread b([&] { on_thread[1] = make_quadrotor_problem("step", full_realism())(x); });
  a.join();
  b.join();
  EXPECT_EQ(on_thread[0], scalar);
  EXPECT_EQ(on_thread[1], scalar);
  EXPECT_NE(make_quadrotor_problem("step", full_realism(2))(x), scalar);
}

// Batch equals scalar under realism, bit for bit, across random gains, some diverging: around the
// paper's gains (each scaled by U[0.5, 1.5]) and across the whole box, where many flights are
// wild, with the same divergences at the same steps (the lanes and the scalar path share one
// arithmetic, plant/sincos.h).
TEST(Realism, BatchEqualsScalarAcrossRandomGains) {
  for (const ModelSettings& s : {full_realism(), with({"noise_angle=2e-3", "drag=0.15",
                                                       "turbulence=moderate", "motor_tau=0.02"})}) {
    const QuadrotorTuningProblem problem = make_quadrotor_problem("step", s);
    std::mt19937_64 random(11);
    for (const bool whole_box : {false, true}) {
      std::vector<double> coordinates;
      const std::size_t count = 11;
      for (std::size_t i = 0; i < count; ++i) {
        std::vector<double> k = problem.paper_point();
        for (std::size_t j = 0; j < k.size(); ++j)
          k[j] = whole_box ? std::uniform_real_distribution<double>(
                                 0.0, problem.upper_bounds()[j])(random)
                           : k[j] * std::uniform_real_distribution<double>(0.5, 1.5)(random);
        if (i % 3 == 0) k[6] = -5.0;  // a negative attitude Kp diverges
        coordinates.insert(coordinates.end(), k.begin(), k.end());
      }
      const PointSet points{coordinates, problem.dimension()};
      std::vector<double> values(count);
      evaluate_quadrotor_batch(problem, points, values);
      int diverged = 0;
      for (std::size_t i = 0; i < count; ++i) {
        const SimulationResult<double> run = problem.simulate(points[i]);
        const double j = problem(points[i]);
        ASSERT_EQ(values[i] >= s.divergence_penalty, run.diverged) << i;
        diverged += run.diverged;
        EXPECT_EQ(values[i], j) << i;
      }
      EXPECT_GE(diverged, 4);
    }
  }
}

// Refill in the flight loop (run_refilling_flight_batch): 20 candidates through the lanes, every
// third diverging at once (a negative attitude Kp) and the rest at random in the box, under each
// kind of flight loop (lagged rotors; a sampled controller with a delay; noise, drag and
// turbulence; all of it). Each candidate's result is its flight alone, bit for bit: the same
// steps, failure time, RMS errors, effort and saturation. And the freed lanes took the next
// candidates: the batch took fewer steps than the three groups of lanes it would fly without.
TEST(Realism, RefilledLanesFlyEachCandidateAsItFliesAlone) {
  using Batch = xsimd::batch<double>;
  constexpr std::size_t kLanes = Batch::size;
  for (const ModelSettings& s :
       {with({"motor_tau=0.02"}), with({"control_rate=250", "control_delay=0.006"}),
        with({"noise_angle=2e-3", "drag=0.15", "turbulence=moderate"}), full_realism(3)}) {
    const QuadrotorTuningProblem problem = make_quadrotor_problem("step", s);
    std::mt19937_64 random(5);
    const std::size_t count = 20;
    std::vector<std::vector<double>> points;
    std::vector<LoopGains<double>> gains;
    for (std::size_t i = 0; i < count; ++i) {
      std::vector<double> k = problem.paper_point();
      for (std::size_t j = 0; j < k.size(); ++j)
        k[j] = std::uniform_real_distribution<double>(0.0, problem.upper_bounds()[j])(random);
      if (i % 3 == 0) k[6] = -5.0;
      points.push_back(k);
      gains.push_back(problem.loop_gains(k));
    }
    std::array<std::size_t, kLanes> in_lane{};
    auto lane_gains = [&] {
      LoopGains<Batch> out;
      for (int loop = 0; loop < kLoopCount; ++loop) {
        double kp[kLanes], ki[kLanes], kd[kLanes];
        for (std::size_t lane = 0; lane < kLanes; ++lane) {
          kp[lane] = gains[in_lane[lane]][loop].kp;
          ki[lane] = gains[in_lane[lane]][loop].ki;
          kd[lane] = gains[in_lane[lane]][loop].kd;
        }
        out[loop] = {Batch::load_unaligned(kp), Batch::load_unaligned(ki),
                     Batch::load_unaligned(kd)};
      }
      return out;
    };
    const QuadrotorParameters& p = s.plant.parameters;
    DecentralizedPid<Batch> pid(lane_gains(), s.pid, p.mass, p.gravity);
    long ticks = 0;
    const std::vector<SimulationResult<double>> runs =
        with_flight_stepper(s, pid, problem.reference_table(), [&](auto& stepper) {
          return run_refilling_flight_batch(
              stepper, s.plant.divergence_angle, hover_rotor_speed(p), count,
              [&](std::size_t lane, std::size_t candidate) {
                in_lane[lane] = candidate;
                pid.set_gains(lane_gains());
              },
              &ticks);
        });
    ASSERT_EQ(runs.size(), count);
    int diverged = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const SimulationResult<double> alone = problem.simulate(points[i]);
      testing::expect_same_run_bits(runs[i], alone, "candidate " + std::to_string(i));
      diverged += alone.diverged;
    }
    EXPECT_GE(diverged, 7);

    const long groups = static_cast<long>((count + kLanes - 1) / kLanes);
    EXPECT_LT(ticks, groups * problem.reference_table().steps());
  }
}

#ifdef QUADTUNE_HAVE_CERES
// The exact gradient (Jets through the sampled controller, its hold and delay, lagged rotors,
// noise, drag and the effort term) against central differences of J.
TEST(Realism, GradientUnderRealismMatchesFiniteDifferences) {
  ModelSettings s = full_realism();
  s.effort_weight = 0.1;
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step", s);
  const std::vector<double> x = problem.paper_point();
  std::vector<double> gradient(x.size());
  const double j = quadrotor_gradient(problem, x, gradient);
  EXPECT_NEAR(j, problem(x), 1e-13 * j);
  double error = 0.0, norm = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<double> up = x, down = x;
    const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
    up[i] += h;
    down[i] -= h;
    const double difference = (problem(up) - problem(down)) / (up[i] - down[i]);
    error += (difference - gradient[i]) * (difference - gradient[i]);
    norm += gradient[i] * gradient[i];
  }
  EXPECT_LT(std::sqrt(error / norm), 1e-5);
  // The residual form's groups still add up to J, the effort's group included.
  std::vector<double> r(problem.residual_count());
  double objective = 0.0;
  ASSERT_TRUE(problem.residuals(x, r, objective));
  double sum = 0.0;
  std::size_t offset = 0;
  for (std::size_t size : problem.residual_groups()) {
    double squares = 0.0;
    for (std::size_t i = offset; i < offset + size; ++i) squares += r[i] * r[i];
    sum += std::sqrt(squares);
    offset += size;
  }
  EXPECT_EQ(offset, r.size());
  EXPECT_NEAR(sum, j, 1e-12 * j);
}

// The derivative-based optimizers run under every setting: ceres-autodiff on the residuals'
// Jacobian, nlopt:LD_LBFGS on the gradient, each improving on its first point.
TEST(Realism, DerivativeOptimizersRunUnderRealism) {
  std::vector<std::string> names = {"ceres-autodiff"};
#ifdef QUADTUNE_HAVE_NLOPT
  names.push_back("nlopt:LD_LBFGS");
#endif
  for (const std::string& name : names) {
    const TuningRun run = run_tuning(builtin_optimizers().make(name), "step", full_realism(), 6, 1);
    ASSERT_GE(run.summary.history.size(), 1u) << name;
    EXPECT_TRUE(std::isfinite(run.summary.best_f)) << name;
    EXPECT_LE(run.summary.best_f, run.summary.history.front().second) << name;
    EXPECT_GT(run.summary.gradient_evaluations, 0u) << name;
  }
}
#endif

}  // namespace
}  // namespace quadtune
