// Google Benchmark JSON, as `quadtune report --bench` reads it (reports/benchmark_data.h).

#include <cmath>

#include "quadtune/reports/benchmark_data.h"
#include "tests/fuzz/fuzz_target.h"

QUADTUNE_FUZZ_TARGET(benchmark_json) {
  using namespace quadtune;
  reports::BenchmarkFile file;
  try {
    file = reports::parse_benchmark_json(std::string(input), "bench.json");
  } catch (const std::invalid_argument&) {
    return;
  }
  for (const auto& [name, entry] : file.entries)
    fuzz::require(std::isfinite(entry.real_time_s) && entry.real_time_s >= 0,
                  "times are finite and not negative");
  for (const char* optimizer : {"pso", "fpa", "random"}) {
    for (const std::optional<double> v :
         {file.tune_seconds_per_evaluation(optimizer), file.tune_seconds_per_run(optimizer),
          file.overhead_seconds_per_evaluation(optimizer)})
      fuzz::require(!v || std::isfinite(*v), "derived times are finite");
  }
  const std::optional<double> step = file.step_evaluation_seconds();
  fuzz::require(!step || std::isfinite(*step), "the step time is finite");
}
