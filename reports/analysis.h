#pragma once

// The numbers of the report for one problem (DESIGN.md section 7), computed from the records with
// the statistics of reports/statistics.h and reports/runtime_profiles.h. The tables, figures and
// findings are all drawn from these.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "reports/campaign_data.h"
#include "reports/runtime_profiles.h"

namespace quadtune::reports {

// Targets f*(1 + 10^-k), k = 0..3 (COCO's relative precisions).
inline constexpr int kTargetCount = 4;

// The significance level of the rank-sum tests, after Holm's correction.
inline constexpr double kSignificance = 0.05;

// The optimizer every other is tested against (the seed paper's).
inline constexpr const char* kReferenceOptimizer = "fpa";

struct AccuracySummary {
  std::size_t runs = 0;
  double median = 0.0, iqr = 0.0, best = 0.0, worst = 0.0;  // final J over seeds
  double diverged_rate = 0.0;  // fraction of runs whose best point diverged
};

enum class Verdict { won, lost, tie };

struct Comparison {
  std::string optimizer;  // tested against kReferenceOptimizer
  double u = 0.0;
  double p_value = 1.0;
  double p_holm = 1.0;
  Verdict verdict = Verdict::tie;
};

struct CostSummary {
  double median_run_s = 0.0;         // wall time per run
  double median_evaluation_s = 0.0;  // wall time per evaluation, run by run
  double mean_evaluations = 0.0;
};

struct OptimizerResults {
  std::string optimizer;
  std::vector<RunHistory> runs;
  std::vector<double> final_j;  // per run, through rankable()
  AccuracySummary accuracy;
  std::array<TargetOutcome, kTargetCount> targets;
  std::vector<EcdfPoint> ecdf_evaluations, ecdf_seconds;
  std::vector<ConvergencePoint> convergence;
  CostSummary cost;
  const RunRecord* best_record = nullptr;  // lowest final J over seeds
};

struct ProblemAnalysis {
  std::string problem;
  double f_star = 0.0;  // the best J in the campaign on this problem
  std::array<double, kTargetCount> targets{};
  double max_evaluations = 0.0;
  double max_seconds = 0.0;
  std::vector<OptimizerResults> optimizers;  // in the campaign's order
  bool has_reference = false;                // kReferenceOptimizer ran on this problem
  std::vector<Comparison> comparisons;       // every other optimizer against it

  const OptimizerResults* find(const std::string& optimizer) const;
};

ProblemAnalysis analyse_problem(const CampaignData& data, const std::string& problem);

// Friedman mean ranks of the optimizers over the problems (blocks), on the median final J; only the
// optimizers that ran on every problem take part.
struct CrossProblemRanking {
  std::vector<std::string> optimizers;
  std::vector<double> mean_ranks;
  double statistic = 0.0, p_value = 1.0;
  std::size_t problems = 0;
};
std::optional<CrossProblemRanking> rank_across_problems(const std::vector<ProblemAnalysis>& all);

// A run's final J as the statistics use it: a record without a finite J counts as worse than every
// diverged run (whose J is at most penalty + 1, MODEL.md section 7), so that quantiles and ranks
// stay defined.
double rankable(double final_j);

}  // namespace quadtune::reports
