#pragma once

// Google Benchmark JSON from quadtune-bench (`--benchmark_out=F --benchmark_out_format=json`, see
// benchmarks/quadtune_bench.cpp): the measurements the cost table uses.

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace quadtune::reports {

struct BenchmarkEntry {
  double real_time_s = 0.0;                // per iteration
  std::map<std::string, double> counters;  // e.g. s_per_eval, best_J, evaluations
};

struct BenchmarkFile {
  std::string path;
  std::string git_revision;  // from the context, when recorded
  // By benchmark name less its run options ("/iterations:1/real_time"); iteration runs only.
  std::map<std::string, BenchmarkEntry> entries;

  // BM_TuneStep/<optimizer>: seconds per evaluation and per run of one `step` tune at its budget.
  std::optional<double> tune_seconds_per_evaluation(const std::string& optimizer) const;
  std::optional<double> tune_seconds_per_run(const std::string& optimizer) const;
  std::optional<double> tune_evaluations(const std::string& optimizer) const;
  // BM_OptimizerOverhead/<optimizer> less BM_Sphere12Objective: the optimizer's own seconds per
  // evaluation.
  std::optional<double> overhead_seconds_per_evaluation(const std::string& optimizer) const;
  // BM_StepEvaluation's seconds per `step` evaluation.
  std::optional<double> step_evaluation_seconds() const;
  // A counter of the named benchmark (its name less the run options), nullopt where absent.
  std::optional<double> counter(const std::string& name, const std::string& key) const;
};

// Throws std::invalid_argument with one line for a missing file, malformed JSON or a file without
// a "benchmarks" list.
BenchmarkFile load_benchmark_file(const std::filesystem::path& path);
// The same on the file's text (`path` names it in messages); the fuzz target's entry point.
BenchmarkFile parse_benchmark_json(const std::string& text, const std::string& path);

}  // namespace quadtune::reports
