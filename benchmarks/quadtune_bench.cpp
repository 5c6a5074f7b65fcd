// quadtune-bench: Google Benchmark measurements of the fitness (docs/benchmarks.md).
//
//   ./build/quadtune-bench --benchmark_out=bench.json --benchmark_out_format=json
//
// The JSON context carries the git revision and the model settings, so a result file says what
// it measured.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <exception>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "benchmarks/plain_loop.h"
#include "quadtune/campaign/campaign.h"
#include "quadtune/campaign/version.h"
#include "quadtune/optimizers/minimize.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/optimizers/test_functions.h"
#include "quadtune/plant/reference_table_cache.h"
#include "quadtune/problems/flight_recording.h"
#include "quadtune/problems/held_out.h"
#include "quadtune/problems/problem_registry.h"
#ifdef QUADTUNE_HAVE_CERES
#include "quadtune/problems/quadrotor_batch.h"
#include "quadtune/problems/quadrotor_derivatives.h"
#endif
#include "quadtune/problems/quadrotor_simulation.h"
#include "quadtune/problems/robust_problem.h"
#include "quadtune/problems/variants.h"
#include "quadtune/util/large_allocations.h"
#include "quadtune/util/thread_cpu.h"

namespace quadtune {
namespace {

// Seconds per `count` units of work, reported by Google Benchmark as a time (e.g. "2.8m").
benchmark::Counter seconds_per(double count) {
  return benchmark::Counter(
      count, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void set_step_counters(benchmark::State& state, long steps) {
  state.SetItemsProcessed(state.iterations());  // `step` evaluations per second
  state.counters["s_per_eval"] = seconds_per(1.0);
  state.counters["s_per_rk4_step"] = seconds_per(static_cast<double>(steps));
}

// Every setting of docs/model.md section 9 on, for BM_StepEvaluationRealism and
// BM_StepBatchRealism: lagged rotors (25 ms), a 500 Hz controller with a 4 ms delay, all four noise
// channels (the levels of docs/model.md section 10), drag 0.15 N s/m against a 3 m/s wind with
// light turbulence, and every scale away from 1.
ModelSettings realism_settings() {
  ModelSettings s;
  for (const char* assignment :
       {"motor_tau=0.025", "control_rate=500", "control_delay=0.004", "noise_position=5e-3",
        "noise_velocity=1e-2", "noise_angle=1e-3", "noise_rate=1e-2", "drag=0.15", "wind_speed=3",
        "wind_direction=0.5", "turbulence=light", "mass_scale=1.1", "Ixx_scale=0.9",
        "Iyy_scale=1.1", "Izz_scale=1.05", "thrust_scale=0.95", "torque_scale=1.05"})
    apply_setting_assignment(s, assignment);
  return s;
}

// One evaluation of the `step` problem at the paper's gains: the shared reference table, 18 states.
void step_evaluation(benchmark::State& state, const ModelSettings& settings) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step", settings);
  const std::vector<double> gains = problem.paper_point();
  double j = 0.0;
  for (auto _ : state) benchmark::DoNotOptimize(j = problem(gains));
  if (j >= settings.divergence_penalty) state.SkipWithError("the paper's gains diverged");
  set_step_counters(state, 10000);
}
void BM_StepEvaluation(benchmark::State& state) {
  step_evaluation(state, ModelSettings{});
}
BENCHMARK(BM_StepEvaluation)->Unit(benchmark::kMillisecond);
// The same under every section-9 setting (realism_settings): target at most 1.5x
// BM_StepEvaluation.
void BM_StepEvaluationRealism(benchmark::State& state) {
  step_evaluation(state, realism_settings());
}
BENCHMARK(BM_StepEvaluationRealism)->Unit(benchmark::kMillisecond);

#ifdef QUADTUNE_HAVE_CERES
// The derivatives of `step` at the paper's gains, to set against BM_StepEvaluation: the exact
// residual Jacobian (the simulation on 12-wide Jets), the same Jacobian by central differences
// (2n + 1 = 25 residual evaluations, as `ceres` takes it) and the exact gradient of J.
void BM_StepResidualJacobianAutodiff(benchmark::State& state) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  const std::vector<double> gains = problem.paper_point();
  std::vector<double> r(problem.residual_count()),
      jacobian(problem.residual_count() * problem.dimension());
  double f = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(quadrotor_residual_jacobian(problem, gains, r, jacobian, f));
  set_step_counters(state, 10000);
}
BENCHMARK(BM_StepResidualJacobianAutodiff)->Unit(benchmark::kMillisecond);

void BM_StepResidualJacobianCentral(benchmark::State& state) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  const std::vector<double> gains = problem.paper_point();
  const std::size_t n = problem.dimension(), m = problem.residual_count();
  std::vector<double> r(m), up(m), down(m), jacobian(m * n);
  double f = 0;
  for (auto _ : state) {
    problem.residuals(gains, r, f);
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<double> x = gains;
      const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
      x[j] = gains[j] + h;
      problem.residuals(x, up, f);
      x[j] = gains[j] - h;
      problem.residuals(x, down, f);
      for (std::size_t i = 0; i < m; ++i) jacobian[i * n + j] = (up[i] - down[i]) / (2 * h);
    }
    benchmark::DoNotOptimize(jacobian.data());
  }
  set_step_counters(state, 10000);
}
BENCHMARK(BM_StepResidualJacobianCentral)->Unit(benchmark::kMillisecond);

void BM_StepGradientAutodiff(benchmark::State& state) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  const std::vector<double> gains = problem.paper_point();
  std::vector<double> gradient(problem.dimension());
  for (auto _ : state) benchmark::DoNotOptimize(quadrotor_gradient(problem, gains, gradient));
  set_step_counters(state, 10000);
}
BENCHMARK(BM_StepGradientAutodiff)->Unit(benchmark::kMillisecond);
#endif
// `count` points of `problem`: the paper's gains scaled by 0.9 + 0.2 i / count, all stable.
std::vector<double> scaled_paper_points(const QuadrotorTuningProblem& problem, std::size_t count) {
  const std::vector<double> paper = problem.paper_point();
  std::vector<double> points;
  for (std::size_t i = 0; i < count; ++i)
    for (double g : paper)
      points.push_back(g * (0.9 + 0.2 * static_cast<double>(i) / static_cast<double>(count)));
  return points;
}

// `width` evaluations of a quadrotor problem through its batch objective, the candidates side by
// side in SIMD lanes (problems/quadrotor_batch.h): items per second are evaluations per second,
// s_per_eval the time per candidate, s_per_rk4_step per RK4 step of one of its flights. The
// candidates are the paper's gains scaled by up to +-10%, all stable, so that no lane stops early.
void batch_evaluations(benchmark::State& state, const QuadrotorTuningProblem& tuning_problem) {
  const auto problem = std::make_shared<const QuadrotorTuningProblem>(tuning_problem);
  const Problem generic = as_generic_problem(problem);
  const std::size_t width = static_cast<std::size_t>(state.range(0));
  const std::vector<double> points = scaled_paper_points(*problem, width);
  std::vector<double> values(width);
  for (auto _ : state) {
    generic.batch_objective(PointSet{points, problem->dimension()}, values);
    benchmark::DoNotOptimize(values.data());
  }
  for (double j : values)
    if (j >= problem->settings().divergence_penalty) state.SkipWithError("a candidate diverged");
  if (values[0] != (*problem)(std::span<const double>(points).first(problem->dimension())))
    state.SkipWithError("not the problem's J");
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(width));
  state.counters["s_per_eval"] = seconds_per(static_cast<double>(width));
  state.counters["s_per_rk4_step"] = seconds_per(
      static_cast<double>(width * problem->flights().size() * problem->reference_table().steps()));
}
void BM_StepBatch(benchmark::State& state) {
  batch_evaluations(state, make_quadrotor_problem("step"));
}
BENCHMARK(BM_StepBatch)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
// The same points' residuals (ceres's path: the lanes' samples recorded into each point's
// residual vector, problems/lane_residuals.h), strided as a Jacobian's columns are: the recorder's
// cost is this over BM_StepBatch at the same width.
void BM_StepResidualBatch(benchmark::State& state) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  const std::size_t width = static_cast<std::size_t>(state.range(0));
  const std::vector<double> points = scaled_paper_points(problem, width);
  const std::size_t m = problem.residual_count();
  std::vector<double> residuals(m * width);
  std::vector<ResidualTarget> targets;
  for (std::size_t i = 0; i < width; ++i) targets.push_back({residuals.data() + i, width});
  std::vector<ResidualOutcome> outcomes(width);
  for (auto _ : state) {
    evaluate_quadrotor_residual_batch(problem, PointSet{points, problem.dimension()}, targets,
                                      outcomes);
    benchmark::DoNotOptimize(residuals.data());
  }
  for (const ResidualOutcome& o : outcomes)
    if (!o.valid) state.SkipWithError("a candidate diverged");
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(width));
  state.counters["s_per_eval"] = seconds_per(static_cast<double>(width));
}
BENCHMARK(BM_StepResidualBatch)->Arg(8)->Unit(benchmark::kMillisecond);
// The same under every section-9 setting: target at most 1.5x BM_StepBatch at the same width.
void BM_StepBatchRealism(benchmark::State& state) {
  batch_evaluations(state, make_quadrotor_problem("step", realism_settings()));
}
BENCHMARK(BM_StepBatchRealism)->Arg(8)->Unit(benchmark::kMillisecond);

// What one robust:step evaluation (16 training variants) costs on each path, s_per_eval per
// point, at the paper's gains scaled by up to +-10% (all stable): its 16 flights one at a time on
// the scalar path (BM_RobustStepScalar: what a sequential optimizer's point cost before the
// variants flew in lanes, the baseline for lane sharing); the point alone, its variants
// side by side in the lanes (BM_RobustStepPoint: `--lane-sharing off`); and 8 points through the
// batch objective, one pass of the lanes per variant (BM_RobustStepBatch/8: what lane sharing
// runs once 8 cells' points are pending). All three give the same J, bit for bit.
void BM_RobustStepScalar(benchmark::State& state) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("robust:step");
  const std::vector<double> point = scaled_paper_points(problem, 1);
  double j = 0.0;
  for (auto _ : state) {
    std::vector<double> flights;
    for (std::size_t f = 0; f < problem.flights().size(); ++f)
      flights.push_back(problem.fitness_of(problem.simulate(point, f)));
    benchmark::DoNotOptimize(j = mean_fitness(flights));
  }
  if (j != problem(point)) state.SkipWithError("not the problem's J");
  state.counters["s_per_eval"] = seconds_per(1.0);
}
BENCHMARK(BM_RobustStepScalar)->Unit(benchmark::kMillisecond);

void BM_RobustStepPoint(benchmark::State& state) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("robust:step");
  const std::vector<double> point = scaled_paper_points(problem, 1);
  for (auto _ : state) benchmark::DoNotOptimize(problem(point));
  state.counters["s_per_eval"] = seconds_per(1.0);
}
BENCHMARK(BM_RobustStepPoint)->Unit(benchmark::kMillisecond);

void BM_RobustStepBatch(benchmark::State& state) {
  batch_evaluations(state, make_quadrotor_problem("robust:step"));
}
BENCHMARK(BM_RobustStepBatch)->Arg(8)->Unit(benchmark::kMillisecond);

// The same evaluation through the literal 38-state ODE (prefilter integrated with the plant):
// what a plain scalar loop of the model costs.
void BM_StepEvaluationFullOde(benchmark::State& state) {
  const ModelSettings settings;
  const Trajectory trajectory = make_scenario("step");
  const LoopGains<double> gains =
      expand_gains(GainLayout::kShared12, std::span<const double>(kPaperGains));
  for (auto _ : state)
    benchmark::DoNotOptimize(simulate_quadrotor_full_ode(settings, trajectory, gains).rmse);
  set_step_counters(state, 10000);
}
BENCHMARK(BM_StepEvaluationFullOde)->Unit(benchmark::kMillisecond);

// The held-out test of one gain vector (problems/held_out.h), the paper's gains: the 32 test
// variants side by side in SIMD lanes on step, figure8, helix and square, 128 flights (7040 s of
// flight) per iteration, with the disturbance tables warm (a process builds them once:
// BM_HeldOutTables). BM_HeldOutScalar flies the same 128 flights one at a time on the scalar path,
// reading the same tables. Both against BM_StepEvaluation in the same run: the cost per cell.
void BM_HeldOut(benchmark::State& state) {
  const ModelSettings base;
  const LoopGains<double> gains =
      expand_gains(GainLayout::kShared12, std::span<const double>(kPaperGains));
  HeldOut h = held_out_test(base, test_set(), gains);  // builds the tables
  for (auto _ : state)
    benchmark::DoNotOptimize((h = held_out_test(base, test_set(), gains)).failures);
  state.counters["failures"] = static_cast<double>(h.failures);
}
BENCHMARK(BM_HeldOut)->Unit(benchmark::kMillisecond);

void BM_HeldOutScalar(benchmark::State& state) {
  const ModelSettings base;
  const LoopGains<double> gains =
      expand_gains(GainLayout::kShared12, std::span<const double>(kPaperGains));
  const DecentralizedPid<double> pid(gains, base.pid, base.plant.parameters.mass,
                                     base.plant.parameters.gravity);
  std::vector<std::shared_ptr<const ReferenceTable>> tables;
  for (const std::string& name : kHeldOutTrajectories)
    tables.push_back(shared_reference_table(name, base.plant.prefilter, base.plant.dt));
  const long longest = tables.back()->steps();  // square's
  double failures = 0.0;
  for (auto _ : state) {
    failures = 0.0;
    for (const Variant& variant : test_set().variants) {
      const PlantSettings plant = apply_variant(base, variant).plant;
      const auto disturbances = shared_disturbance_table(plant, longest);
      for (const auto& table : tables)
        failures += with_flight_kind(plant, [&](auto lagged, auto sampled) {
          FlightStepper<DecentralizedPid<double>, decltype(lagged)::value, decltype(sampled)::value>
              stepper(plant, pid, *table, disturbances->view(), control_schedule(plant));
          return run_flight(stepper, plant.divergence_angle, hover_rotor_speed(plant.parameters))
              .diverged;
        });
    }
  }
  state.counters["failures"] = failures;
}
BENCHMARK(BM_HeldOutScalar)->Unit(benchmark::kMillisecond)->Iterations(2);

// What a process pays once before its first held-out test: the 32 variants' disturbance tables
// for the longest trajectory (square, 80 s).
void BM_HeldOutTables(benchmark::State& state) {
  const ModelSettings base;
  const long steps = shared_reference_table("square", base.plant.prefilter, base.plant.dt)->steps();
  for (auto _ : state)
    for (const Variant& variant : test_set().variants)
      benchmark::DoNotOptimize(make_disturbance_table(apply_variant(base, variant).plant, steps));
}
BENCHMARK(BM_HeldOutTables)->Unit(benchmark::kMillisecond)->Iterations(2);

// The plain loop the speed targets are measured against (benchmarks/plain_loop.h): one `step`
// flight as a plain 38-state RK4 loop with five right-hand sides per step, at the paper's gains.
// BM_StepEvaluation and BM_StepBatch/<width> are measured against it in the same run.
void BM_StepPlainLoop(benchmark::State& state) {
  // Checked once, outside the timed loop: a value read back after DoNotOptimize may be garbage
  // (its "+r" constraint tells GCC that the asm may have changed it).
  const double j = plain::fly(plain::Scenario::kStep, kPaperGains.data()).j;
  if (std::abs(j - 0.436295) > 0.436295e-4) {
    state.SkipWithError(("not docs/model.md section 8's J: " + std::to_string(j)).c_str());
    return;
  }
  for (auto _ : state) {
    plain::Result result = plain::fly(plain::Scenario::kStep, kPaperGains.data());
    benchmark::DoNotOptimize(result);
  }
  set_step_counters(state, 10000);
}
BENCHMARK(BM_StepPlainLoop)->Unit(benchmark::kMillisecond);

// Building a scenario's reference table, which every problem does once.
void BM_StepReferenceTable(benchmark::State& state) {
  const ModelSettings settings;
  const Trajectory trajectory = make_scenario("step");
  for (auto _ : state)
    benchmark::DoNotOptimize(
        ReferenceTable(trajectory, settings.plant.prefilter, settings.plant.dt).steps());
}
BENCHMARK(BM_StepReferenceTable)->Unit(benchmark::kMillisecond);

// Single flights (`quadtune simulate`, the report's figures, the generalisation scores) at the
// paper's gains, against the plain reference loop in the same run. Arg: the scenario's index
// in scenario_names() (0 step, 1 figure8, 2 helix, 3 square); s_per_rk4_step per step of T/dt.
const std::string& scenario_arg(benchmark::State& state) {
  const std::string& name = scenario_names().at(static_cast<std::size_t>(state.range(0)));
  state.SetLabel(name);
  return name;
}
void set_flight_counters(benchmark::State& state, long steps) {
  state.counters["s_per_flight"] = seconds_per(1.0);
  state.counters["s_per_rk4_step"] = seconds_per(static_cast<double>(steps));
}

// The plain reference loop (benchmarks/plain_loop.h): a plain 38-state RK4 loop with five
// right-hand sides per step, the cost that a single flight must not exceed.
void BM_PlainLoopFlight(benchmark::State& state) {
  const std::string& name = scenario_arg(state);
  plain::Scenario scenario = plain::Scenario::kStep;
  if (!plain::scenario_named(name.c_str(), scenario)) state.SkipWithError("no such scenario");
  plain::Result r;
  for (auto _ : state) benchmark::DoNotOptimize(r = plain::fly(scenario, kPaperGains.data()));
  set_flight_counters(state, std::lround(plain::duration(scenario) / 1e-3));
}
BENCHMARK(BM_PlainLoopFlight)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// What `quadtune simulate --scenario S` computes: a recorded flight (the flight loop, its
// metrics), its filtered references built for it: a References of the scenario, then the flight.
template <class References>
void recorded_flight(benchmark::State& state) {
  const ModelSettings settings;
  const Trajectory trajectory = make_scenario(scenario_arg(state));
  const LoopGains<double> gains =
      expand_gains(GainLayout::kShared12, std::span<const double>(kPaperGains));
  long steps = 0;
  for (auto _ : state) {
    const References references(trajectory, settings.plant.prefilter, settings.plant.dt);
    const SimulationResult<double> run =
        simulate_recorded(settings, references, gains, [](const FlightSample&) {});
    benchmark::DoNotOptimize(run.rmse.data());
    steps = run.planned_steps;
  }
  set_flight_counters(state, steps);
}
// On the scenario's ReferenceStream (plant/reference_stream.h), as `simulate` flies it now.
void BM_SingleFlight(benchmark::State& state) {
  recorded_flight<ReferenceStream>(state);
}
BENCHMARK(BM_SingleFlight)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
// On a ReferenceTable built for the flight, as it flew before the stream.
void BM_SingleFlightOnATable(benchmark::State& state) {
  recorded_flight<ReferenceTable>(state);
}
BENCHMARK(BM_SingleFlightOnATable)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// A result record's generalisation scores (figure8, helix, square at the best gains): one stream
// per scenario, as campaign cells fly them; against the same flights on the process-wide shared
// tables, as they were flown before (warm: built once, outside the timing).
void BM_Generalisation(benchmark::State& state) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  const std::vector<double> x = problem.paper_point();
  for (auto _ : state) benchmark::DoNotOptimize(generalisation(problem, x).data());
  state.counters["s_per_cell"] = seconds_per(1.0);
}
BENCHMARK(BM_Generalisation)->Unit(benchmark::kMillisecond);
void BM_GeneralisationOnSharedTables(benchmark::State& state) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  const LoopGains<double> gains = problem.loop_gains(problem.paper_point());
  const ModelSettings& s = problem.settings();
  for (auto _ : state)
    for (const char* scenario : {"figure8", "helix", "square"})
      benchmark::DoNotOptimize(
          simulate_quadrotor(s, *shared_reference_table(scenario, s.plant.prefilter, s.plant.dt),
                             gains)
              .rmse.data());
  state.counters["s_per_cell"] = seconds_per(1.0);
}
BENCHMARK(BM_GeneralisationOnSharedTables)->Unit(benchmark::kMillisecond);

// The objective alone: sphere:12, the cheap function of the overhead benchmarks.
void BM_Sphere12Objective(benchmark::State& state) {
  const Problem sphere = make_test_function("sphere:12");
  std::vector<double> x(12, 0.3);
  for (auto _ : state) {
    x[0] += 1e-9;
    benchmark::DoNotOptimize(sphere.objective(x));
  }
  state.counters["s_per_eval"] = seconds_per(1.0);
}
BENCHMARK(BM_Sphere12Objective);

// A whole run on sphere:12: its time per evaluation, less BM_Sphere12Objective's, is what the
// optimizer itself costs per evaluation (target: under 1% of one `step` evaluation).
void optimizer_overhead(benchmark::State& state, const std::string& name) {
  const Optimizer optimizer = builtin_optimizers().make(name);
  const Problem sphere = make_test_function("sphere:12");
  constexpr std::size_t kBudget = 20000;
  double evaluations = 0;
  for (auto _ : state) {
    const Summary s = minimize(optimizer, sphere, {kBudget, 1, {}});
    evaluations += static_cast<double>(s.evaluations);
    benchmark::DoNotOptimize(s.best_f);
  }
  state.counters["s_per_eval"] =
      benchmark::Counter(evaluations, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// One full `tune` run on `step` at a small budget, with the best J it reached and the evaluations
// it spent as counters.
constexpr std::size_t kTuneBudget = 200;
constexpr std::uint64_t kTuneSeed = 1;

void tune_run(benchmark::State& state, const std::string& name) {
  const Optimizer optimizer = builtin_optimizers().make(name);
  const Problem step = make_problem("step");
  Summary summary;
  for (auto _ : state) summary = minimize(optimizer, step, {kTuneBudget, kTuneSeed, {}});
  state.counters["best_J"] = summary.best_f;
  state.counters["evaluations"] = static_cast<double>(summary.evaluations);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(summary.evaluations));
}

// CPU time per evaluation of a whole run on `step` at budget 1000 (seed 1), optimizer and
// evaluations together, outside a campaign (no lane sharing): `cpu_s_per_eval` of `ceres` (its
// difference Jacobians' stencils and trial points as batches of residuals in the lanes) against
// `cmaes` (a generation of 11 points a batch) in one run is the issue's target, at most 1.5x.
constexpr std::size_t kCpuPerEvaluationBudget = 1000;

void cpu_per_evaluation(benchmark::State& state, const std::string& name) {
  const Optimizer optimizer = builtin_optimizers().make(name);
  const Problem step = make_problem("step");
  double evaluations = 0, cpu_seconds = 0;
  Summary summary;
  for (auto _ : state) {
    const double before = thread_cpu_seconds();
    summary = minimize(optimizer, step, {kCpuPerEvaluationBudget, kTuneSeed, {}});
    cpu_seconds += thread_cpu_seconds() - before;
    evaluations += static_cast<double>(summary.evaluations);
  }
  state.counters["best_J"] = summary.best_f;
  state.counters["evaluations"] = static_cast<double>(summary.evaluations);
  state.counters["cpu_s_per_eval"] = cpu_seconds / evaluations;
}

// Thread scaling: `threads` independent runs on `step` (as campaign cells are) on as many threads.
// Items per second are `step` evaluations per second over all threads. Two kinds of cell:
// random search evaluates SIMD batches, LN_BOBYQA one scalar point at a time.
void BM_CellThreadScaling(benchmark::State& state, const char* optimizer_name) {
  const std::size_t threads = static_cast<std::size_t>(state.range(0));
  const Optimizer optimizer = builtin_optimizers().make(optimizer_name);
  const Problem step = make_problem("step");
  constexpr std::size_t kBudget = 100;
  for (auto _ : state) {
    std::vector<std::thread> workers;
    for (std::size_t t = 0; t < threads; ++t)
      workers.emplace_back([&, t] {
        benchmark::DoNotOptimize(minimize(optimizer, step, {kBudget, t + 1, {}}).best_f);
      });
    for (std::thread& w : workers) w.join();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(threads * kBudget));
}
BENCHMARK_CAPTURE(BM_CellThreadScaling, batch_random, "random")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
#ifdef QUADTUNE_HAVE_NLOPT
BENCHMARK_CAPTURE(BM_CellThreadScaling, scalar_bobyqa, "nlopt:LN_BOBYQA")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
#endif

// Lane sharing (campaign/shared_evaluator.h): a campaign of sequential cells, nlopt:LN_BOBYQA and
// nlopt:LN_SBPLX over `seeds` seeds on `problem`, run as `quadtune campaign --jobs 1` runs its
// cells (records and their generalisation flights included), with --lane-sharing on or off.
// Items per second are evaluations per second of the whole campaign; on/off of the same problem
// in one run is the speed-up. Every quadrotor record also carries its held-out test (128 flights,
// the same cost on and off, on the one core), which for these short cells is much of the wall
// time: `evals_per_s_tuning` leaves the records' held_out.seconds out, the speed-up of the
// tuning itself.
void lane_sharing_campaign(benchmark::State& state, const std::string& problem, std::size_t seeds,
                           std::size_t budget, bool sharing) {
  const OptimizerRegistry registry = builtin_optimizers();
  const CampaignConfig config = parse_campaign_config(
      R"({"optimizers": [{"name": "nlopt:LN_BOBYQA"}, {"name": "nlopt:LN_SBPLX"}], "problems": [")" +
          problem + R"("], "seeds": )" + std::to_string(seeds) +
          ", \"budget\": " + std::to_string(budget) + ", \"seed\": 1}",
      registry);
  const std::vector<CampaignCell> cells = campaign_cells(config);
  std::size_t evaluations = 0;
  double held_out_seconds = 0.0, wall_seconds = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const std::exception_ptr error = run_cells(
        config, registry, cells, 1,
        [&](const std::string& record, std::size_t count) {
          evaluations += count;
          const nlohmann::json held_out = nlohmann::json::parse(record).at("held_out");
          if (held_out.is_object()) held_out_seconds += held_out.at("seconds").get<double>();
        },
        {}, sharing);
    wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (error) state.SkipWithError("a cell failed");
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(evaluations));
  state.counters["cells"] = static_cast<double>(cells.size());
  state.counters["held_out_s"] = held_out_seconds;
  state.counters["evals_per_s_tuning"] =
      static_cast<double>(evaluations) / std::max(wall_seconds - held_out_seconds, 1e-9);
}

void register_lane_sharing_benchmarks() {
  if (!builtin_optimizers().contains("nlopt:LN_BOBYQA")) return;  // a build without NLopt
  struct Size {
    const char* problem;
    std::size_t seeds, budget;
  };
  for (const Size& size : {Size{"step", 32, 60}, Size{"robust:step", 16, 16}}) {
    try {
      make_problem(size.problem);
    } catch (const std::invalid_argument&) {
      continue;  // robust:step is not in this build yet
    }
    for (const bool sharing : {false, true})
      benchmark::RegisterBenchmark(
          ("BM_LaneSharingCampaign/" + std::string(size.problem) + (sharing ? "/on" : "/off"))
              .c_str(),
          lane_sharing_campaign, std::string(size.problem), size.seeds, size.budget, sharing)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->Iterations(1);
  }
}

void register_optimizer_benchmarks() {
  const OptimizerRegistry registry = builtin_optimizers();
  for (const OptimizerInfo& info : registry.list()) {
    if (info.name.find('<') != std::string::npos) continue;  // a family, such as nlopt:<ALG>
    if (!info.single_objective) continue;  // a multi-objective one (nsga2): no sphere to run on
    benchmark::RegisterBenchmark(("BM_OptimizerOverhead/" + info.name).c_str(), optimizer_overhead,
                                 info.name)
        ->Unit(benchmark::kMillisecond);
  }
  std::vector<std::string> tuned;
  for (const OptimizerInfo& info : registry.list())
    if (info.name.find('<') == std::string::npos && info.single_objective)
      tuned.push_back(info.name);
  for (const char* member : {"nlopt:LN_BOBYQA", "nlopt:LN_SBPLX", "nlopt:GN_CRS2_LM"}) {
    try {
      registry.make(member);
      tuned.emplace_back(member);
    } catch (const std::invalid_argument&) {
      // this build has no NLopt
    }
  }
  for (const std::string& name : tuned)
    benchmark::RegisterBenchmark(("BM_TuneStep/" + name).c_str(), tune_run, name)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
  for (const char* name : {"cmaes", "ceres"})
    if (registry.contains(name))
      benchmark::RegisterBenchmark((std::string("BM_TuneCpuPerEvaluation/") + name).c_str(),
                                   cpu_per_evaluation, std::string(name))
          ->Unit(benchmark::kMillisecond)
          ->Iterations(2);
}

}  // namespace
}  // namespace quadtune

int main(int argc, char** argv) {
  // As the quadtune tool does (util/large_allocations.h), so that benchmarks measure its costs.
  quadtune::keep_large_allocations_in_the_heap();
  benchmark::Initialize(&argc, argv);
  quadtune::register_optimizer_benchmarks();
  quadtune::register_lane_sharing_benchmarks();
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::AddCustomContext("git_revision", quadtune::git_revision());
  benchmark::AddCustomContext("model_settings",
                              quadtune::to_json(quadtune::ModelSettings{}).dump());
  benchmark::AddCustomContext("realism_settings",
                              quadtune::to_json(quadtune::realism_settings()).dump());
  benchmark::AddCustomContext("fitness_scenario", "step");
  benchmark::AddCustomContext("tune_budget", std::to_string(quadtune::kTuneBudget));
  benchmark::AddCustomContext("seeds",
                              "BM_TuneStep: " + std::to_string(quadtune::kTuneSeed) +
                                  "; BM_OptimizerOverhead: 1; BM_CellThreadScaling: 1..threads");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
