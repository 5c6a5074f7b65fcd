// quadtune-bench: Google Benchmark measurements of the fitness (DESIGN.md section 8).
//
//   ./build/quadtune-bench --benchmark_out=bench.json --benchmark_out_format=json
//
// The JSON context carries the git revision and the model settings, so a result file says what
// it measured.

#include <benchmark/benchmark.h>

#include <span>

#include "benchmarks/problem_registry.h"
#include "benchmarks/quadrotor_simulation.h"
#include "benchmarks/version.h"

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

// One evaluation of the `step` problem at the paper's gains: the shared reference table, 18 states.
void BM_StepEvaluation(benchmark::State& state) {
  const QuadrotorTuningProblem problem = make_quadrotor_problem("step");
  const std::vector<double> gains = problem.paper_point();
  for (auto _ : state) benchmark::DoNotOptimize(problem(gains));
  set_step_counters(state, 10000);
}
BENCHMARK(BM_StepEvaluation)->Unit(benchmark::kMillisecond);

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

// Building a scenario's reference table, which every problem does once.
void BM_StepReferenceTable(benchmark::State& state) {
  const ModelSettings settings;
  const Trajectory trajectory = make_scenario("step");
  for (auto _ : state)
    benchmark::DoNotOptimize(
        ReferenceTable(trajectory, settings.plant.prefilter, settings.plant.dt).steps());
}
BENCHMARK(BM_StepReferenceTable)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace quadtune

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::AddCustomContext("git_revision", quadtune::git_revision());
  benchmark::AddCustomContext("model_settings",
                              quadtune::to_json(quadtune::ModelSettings{}).dump());
  benchmark::AddCustomContext("fitness_scenario", "step");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
