#pragma once

// Costs that belong to the optimizer (docs/reports.md, cost): a run's cost is its optimizer's own
// CPU time outside evaluations (the record's cost field, campaign/result_record.h) plus, for the
// points it sent down each evaluation path, the problem's own cost per point on that path, from
// Google Benchmark JSON where it measured the problem and else timed once by the report
// (reports/evaluation_timer.h). Neither depends on what else the campaign ran beside the cell, as
// wall_s does (lane sharing, robust cells on the same cores), so wall_s is context only.

#include <optional>
#include <string>
#include <vector>

#include "quadtune/reports/benchmark_data.h"
#include "quadtune/reports/campaign_data.h"
#include "quadtune/reports/evaluation_timer.h"

namespace quadtune::reports {

// The problem's seconds per point on each path, and where each number came from.
struct ProblemCosts {
  std::string problem;
  PathSeconds seconds;
  std::vector<std::string> sources;  // e.g. "objective: Google Benchmark BM_StepEvaluation"
  std::string missing;               // why some path has no number, where so

  // Seconds of problem evaluation for a record's points, nullopt where a path it used has none.
  std::optional<double> evaluation_seconds(const RecordCost& cost) const;
};

// The paths some record of `problem` used.
EvaluationPaths paths_used(const std::vector<const RunRecord*>& records);

// From `bench` for each path it measured on this problem, the rest from `timer` (either may be
// null). Never throws: a path neither gives is left without a number, and `missing` says why.
ProblemCosts problem_costs(const std::string& problem, const EvaluationPaths& used,
                           const BenchmarkFile* bench, const EvaluationTimer* timer);

struct OptimizerCosts {
  std::size_t runs = 0, costed_runs = 0;  // runs, and those whose record has a cost
  double mean_evaluations = 0.0;
  // Median over the costed runs of optimizer_cpu_s / evaluations; nullopt without any.
  std::optional<double> overhead_per_evaluation_s;
  // The points' shares by path (objective and residuals count as the scalar path).
  double scalar_share = 0.0, batch_share = 0.0, derivative_share = 0.0;
  // Median over the costed runs of the problem's seconds per evaluation on the paths the run used.
  std::optional<double> problem_per_evaluation_s;
  // Median over the costed runs of optimizer CPU + problem seconds: what a run costs.
  std::optional<double> per_run_s;
  double median_wall_s = 0.0;                 // context: depends on the campaign
  double median_wall_per_evaluation_s = 0.0;  // context
};
OptimizerCosts optimizer_costs(const std::vector<const RunRecord*>& records,
                               const ProblemCosts& problem);

// A run's modelled seconds (optimizer CPU + its points' problem cost), nullopt without a cost or
// without the problem's number on a path it used.
std::optional<double> modelled_run_seconds(const RunRecord& record, const ProblemCosts& problem);

}  // namespace quadtune::reports
