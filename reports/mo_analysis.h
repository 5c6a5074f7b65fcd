#pragma once

// The numbers of the report for one multi-objective problem (docs/multi-objective.md), computed
// from the records' `mo` fields (reports/mo_data.h):
//
//   - final hypervolume per run, its median and interquartile range per optimizer, the optimizers
//     ranked by median, and a two-sided rank-sum test of each against the baseline (by default the
//     best by median hypervolume), Holm-corrected;
//   - empirical attainment surfaces (Fonseca & Fleming 1996; Grunert da Fonseca, Fonseca & Hall
//     2001; the eaf package of Lopez-Ibanez, Paquete & Stutzle 2010): the k%-attainment surface is
//     the boundary of the objective vectors that at least ceil(k n / 100) of the n runs' fronts
//     weakly dominate; 50% is the median, 25% and 75% bound the band;
//   - runtime ECDFs of the hypervolume gap, as bbob-biobj draws them (Brockhoff et al., "Using
//     well-understood single-objective functions in multiobjective black-box optimization test
//     suites", 2016; cocopp): the gap of a run after t evaluations is the reference front's
//     hypervolume minus the run's, and the ECDF is the fraction of (run, target) pairs with the gap
//     at or below the target, over targets 10^0 down to 10^-3 (5 a decade);
//   - the held-out test (docs/model.md section 10) of the front's three points: per optimizer and
//   point,
//     the median failure rate over the runs and the median survivors' mean J.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "quadtune/reports/analysis.h"
#include "quadtune/reports/campaign_data.h"
#include "quadtune/reports/runtime_profiles.h"

namespace quadtune::reports {

// The points of a staircase in objective space, by increasing first objective (the second
// decreasing): the surface runs right from each point to the next one's first objective, then
// down to it.
using Staircase = std::vector<std::array<double, 2>>;

// The k-attainment surface of a set of fronts: the boundary of the objective vectors that at
// least `k` of the fronts weakly dominate (1 <= k <= fronts.size()). Non-finite points are
// ignored.
Staircase attainment_surface(const std::vector<std::vector<std::array<double, 2>>>& fronts,
                             std::size_t k);
// The number of runs of n that a p-attainment surface needs: ceil(p n), at least 1.
std::size_t attaining_runs(double p, std::size_t n);

// The hypervolume-gap targets of the ECDFs, largest first.
std::vector<double> hypervolume_gap_targets();

struct PointTestSummary {
  std::string point;                           // "best_J", "best_effort", "knee"
  std::size_t runs = 0;                        // runs with a test of this point
  double median_failure_rate = 0.0;            // over all test flights
  std::optional<double> median_survivor_j;     // median over runs of the survivors' mean J
  std::size_t runs_without_survivors = 0;      // whose mean J is null on some trajectory
  double median_j = 0.0, median_effort = 0.0;  // the point's training objectives, medians
};

struct MultiObjectiveOptimizerResults {
  std::string optimizer;
  std::vector<const RunRecord*> runs;
  std::vector<double> final_hypervolume;  // per run, in runs' order
  double median_hypervolume = 0.0, iqr_hypervolume = 0.0;
  std::size_t median_front_size = 0;
  Staircase best_surface, median_surface, worst_surface;  // 25%, 50%, 75%
  std::vector<EcdfPoint> gap_ecdf;
  std::optional<Comparison> against_baseline;  // absent for the baseline itself
  std::vector<PointTestSummary> tests;         // best_J, best_effort, knee, where tested
};

struct MultiObjectiveAnalysis {
  std::string problem;
  std::vector<std::string> objectives;
  std::optional<HypervolumeFrame> frame;  // the records' (the first one's)
  // The gaps' reference: the frame's reference-front hypervolume, or the campaign's best final
  // hypervolume where the frame has none (reference_is_campaign_best).
  double reference_hypervolume = 0.0;
  bool reference_is_campaign_best = false;
  std::string baseline;
  std::vector<MultiObjectiveOptimizerResults> optimizers;  // by median hypervolume, best first
  double max_evaluations = 0.0;
  std::vector<std::string> notes;  // one line each: differing frames, runs above the reference

  const MultiObjectiveOptimizerResults* find(const std::string& optimizer) const;
};

// Whether the campaign's records of `problem` are multi-objective runs.
bool is_multi_objective(const CampaignData& data, const std::string& problem);

// The baseline of the rank-sum tests is `baseline`, or where it is empty or did not run on the
// problem (a note says so) the optimizer with the best median hypervolume. Throws
// std::invalid_argument for a problem without multi-objective records.
MultiObjectiveAnalysis analyse_multi_objective(const CampaignData& data, const std::string& problem,
                                               const std::string& baseline = "");

}  // namespace quadtune::reports
