#pragma once

// The numbers of the report for one problem (docs/reports.md), computed from the records with
// the statistics of reports/statistics.h, reports/significance.h and reports/runtime_profiles.h.
// The tables, figures and findings are all drawn from these.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "quadtune/reports/benchmark_data.h"
#include "quadtune/reports/campaign_data.h"
#include "quadtune/reports/costs.h"
#include "quadtune/reports/evaluation_timer.h"
#include "quadtune/reports/reference_optima.h"
#include "quadtune/reports/runtime_profiles.h"
#include "quadtune/reports/significance.h"

namespace quadtune::reports {

// Targets f_ref(1 + 10^-k), k = 0..3 (COCO's relative precisions), with f_ref the problem's
// reference optimum (reports/reference_optima.h); where f_ref <= 0 (the test functions' 0) they
// are absolute, f_ref + 10^-k. A problem without a reference uses the campaign's best J instead.
inline constexpr int kTargetCount = 4;

// The default baseline, where it ran: the seed paper's optimizer.
inline constexpr const char* kPaperOptimizer = "fpa";

// How the report chooses what to test against, and what else it computes.
struct AnalysisOptions {
  std::string baseline;    // empty: kPaperOptimizer where it ran, else the best by median J
  bool all_pairs = false;  // also every pair, Holm over all pairs
  const BenchmarkFile* bench = nullptr;
  const EvaluationTimer* timer = nullptr;
};

struct AccuracySummary {
  std::size_t runs = 0;
  double median = 0.0, iqr = 0.0, best = 0.0, worst = 0.0;  // final J over seeds
  double diverged_rate = 0.0;  // fraction of runs whose best point diverged
};

struct OptimizerResults {
  std::string optimizer;
  std::vector<RunHistory> runs;
  std::vector<double> final_j;  // per run, through rankable()
  AccuracySummary accuracy;
  std::array<TargetOutcome, kTargetCount> targets;
  std::vector<EcdfPoint> ecdf_evaluations, ecdf_seconds;
  std::vector<ConvergencePoint> convergence;
  OptimizerCosts cost;
  const RunRecord* best_record = nullptr;  // lowest final J over seeds
};

// A run whose best J lies below the problem's f_ref: the reference file should be updated.
struct BelowReference {
  std::string optimizer;
  unsigned long long seed = 0;
  double j = 0.0;
  std::vector<double> x;
};

struct ProblemAnalysis {
  std::string problem;
  double f_star = 0.0;                        // the best J in the campaign on this problem
  std::optional<ReferenceOptimum> reference;  // from the reference file, where it lists the problem
  double target_base = 0.0;                   // f_ref, or f_star without a reference
  std::array<double, kTargetCount> targets{};
  std::array<std::string, kTargetCount> target_names;  // e.g. "f_ref(1+10^-2)"
  std::vector<BelowReference> below_reference;         // best first; never for an analytic f_ref
  double max_evaluations = 0.0;
  double max_budget = 0.0;   // the largest budget of the problem's records: the figures' x range
  double max_seconds = 0.0;  // of the runs' seconds (modelled where the records have a cost)
  bool modelled_seconds = false;             // every run's seconds are modelled, not wall_s
  std::size_t seeds = 0;                     // the most runs any optimizer has
  std::vector<OptimizerResults> optimizers;  // in the campaign's order
  ProblemCosts problem_costs;

  // The baseline every other optimizer is tested against, and why it is the one; empty with a
  // single optimizer.
  std::string baseline, baseline_reason;
  std::vector<Comparison> comparisons;  // every other optimizer against the baseline
  SignificanceFloor floor;              // what those comparisons can show
  std::optional<PairwiseMatrix> pairs;  // with AnalysisOptions::all_pairs

  const OptimizerResults* find(const std::string& optimizer) const;
  // The optimizers from the lowest median final J to the highest (the campaign's order on ties).
  std::vector<const OptimizerResults*> by_median() const;
  // The comparison of `optimizer` against the baseline, where there is one.
  const Comparison* comparison_of(const std::string& optimizer) const;
};

// Throws std::invalid_argument when options.baseline names an optimizer without a single record
// in the campaign.
ProblemAnalysis analyse_problem(const CampaignData& data, const std::string& problem,
                                const AnalysisOptions& options = {},
                                const ReferenceOptima& optima = ReferenceOptima::builtin());

// The baseline rule on its own: `requested` where it ran on the problem, else kPaperOptimizer
// where it ran, else the first of `by_median`; with the sentence saying which rule chose it.
std::pair<std::string, std::string> choose_baseline(const std::string& requested,
                                                    const std::vector<std::string>& ran,
                                                    const std::string& best_by_median);

// One line for a --baseline that ran nowhere in the campaign, else "".
std::string baseline_error(const CampaignData& data, const std::string& requested);

// Friedman mean ranks of the optimizers over the problems (blocks), on the median final J; only the
// optimizers that ran on every problem take part. Sorted by mean rank, best first.
struct CrossProblemRanking {
  std::vector<std::string> optimizers;
  std::vector<double> mean_ranks;
  double statistic = 0.0, p_value = 1.0;
  double smallest_p = 1.0;  // the least p so few problems allow (friedman_smallest_p)
  std::size_t problems = 0;
};
std::optional<CrossProblemRanking> rank_across_problems(const std::vector<ProblemAnalysis>& all);

// A run's final J as the statistics use it: a record without a finite J counts as worse than every
// diverged run (whose J is at most penalty + 1, docs/model.md section 7), so that quantiles and
// ranks stay defined.
double rankable(double final_j);

}  // namespace quadtune::reports
