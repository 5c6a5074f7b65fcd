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
#include "reports/reference_optima.h"
#include "reports/runtime_profiles.h"

namespace quadtune::reports {

// Targets f_ref(1 + 10^-k), k = 0..3 (COCO's relative precisions), with f_ref the problem's
// reference optimum (reports/reference_optima.h); where f_ref <= 0 (the test functions' 0) they
// are absolute, f_ref + 10^-k. A problem without a reference uses the campaign's best J instead.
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

// One rank-sum test to run: sample a (named) against sample b.
struct PairedSamples {
  std::string name;
  std::vector<double> a, b;
};
// The two-sided rank-sum test of each a against its b, Holm-corrected over all of them; won (a
// lower) or lost at kSignificance after the correction, otherwise tie. In the order given.
std::vector<Comparison> rank_sum_comparisons(const std::vector<PairedSamples>& tests);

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
  double max_seconds = 0.0;
  std::vector<OptimizerResults> optimizers;  // in the campaign's order
  bool has_reference = false;                // kReferenceOptimizer ran on this problem
  std::vector<Comparison> comparisons;       // every other optimizer against it

  const OptimizerResults* find(const std::string& optimizer) const;
};

ProblemAnalysis analyse_problem(const CampaignData& data, const std::string& problem,
                                const ReferenceOptima& optima = ReferenceOptima::builtin());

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
