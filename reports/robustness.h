#pragma once

// The numbers of the report's robustness part (MODEL.md section 10, DESIGN.md section 7): per
// problem, the optimizers ranked on the test set over seeds, by the median failure rate over the
// 128 test flights first and then by the median of the survivors' mean J, each with a rank-sum
// test against fpa, Holm-corrected; per trajectory the failure rate, J, effort and saturation;
// and nominal (`step`) against robust (`robust:step`) training judged on the same test set.

#include <optional>
#include <string>
#include <vector>

#include "reports/analysis.h"
#include "reports/campaign_data.h"

namespace quadtune::reports {

// The problems whose side-by-side table is the robustness headline.
inline constexpr const char* kNominalProblem = "step";
inline constexpr const char* kRobustProblem = "robust:step";

// The median (type 7, as reports/statistics.h) with a null (no survivor) ranking after every
// number (INTERFACES.md section 2): nullopt where the median reaches a null; nullopt when empty.
std::optional<double> median_nulls_last(const std::vector<std::optional<double>>& values);
// The median of the numbers alone, nullopt when there is none.
std::optional<double> median_of_present(const std::vector<std::optional<double>>& values);

// One trajectory of the test set, over an optimizer's seeds.
struct TrajectoryRobustness {
  std::string trajectory;
  double median_failure_rate = 0.0;
  unsigned long long failures = 0, flights = 0;        // summed over the seeds
  std::optional<double> median_mean_j, median_cvar_j;  // nulls last
  // Over the seeds with survivors only: descriptive, not a ranking.
  std::optional<double> median_effort, median_saturation;
};

struct OptimizerRobustness {
  std::string optimizer;
  std::vector<unsigned long long> seeds;      // of the records with held_out
  std::vector<double> failure_rates;          // per record, over its 128 flights
  std::vector<std::optional<double>> mean_j;  // per record: the survivors' mean J, or null
  double median_failure_rate = 0.0;
  std::optional<double> median_mean_j;           // nulls last
  unsigned long long failures = 0, flights = 0;  // summed over the seeds
  std::vector<TrajectoryRobustness> trajectories;
  // Against kReferenceOptimizer (absent for it, or when it did not run): lower is a win.
  std::optional<Comparison> failure_test, mean_j_test;
};

struct ProblemRobustness {
  std::string problem;
  std::vector<OptimizerRobustness> ranked;  // rank 1 (the leader) first
  std::vector<std::string> trajectories;    // every trajectory a record holds, in its order
  std::size_t records = 0;                  // records of the problem with held_out
  std::size_t without_held_out = 0;         // records of the problem without it (not counted)
  bool has_reference = false;               // kReferenceOptimizer has held_out records
  // The test set as the first record names it (every record of a campaign flies the same one).
  std::string distribution;
  unsigned long long set_seed = 0, variants = 0;

  const OptimizerRobustness* find(const std::string& optimizer) const;
};

// The ranking as MODEL.md section 10 orders it: the median failure rate, then the median mean J
// (a null after every number), then the campaign's order.
bool ranks_before(const OptimizerRobustness& a, const OptimizerRobustness& b);

// nullopt when no record of `problem` holds held_out (an older campaign, or not a quadrotor one).
std::optional<ProblemRobustness> analyse_robustness(const CampaignData& data,
                                                    const std::string& problem);

// Each optimizer trained on the nominal problem and on the robust one, judged on the same test set.
struct TrainingRow {
  std::string optimizer;
  const OptimizerRobustness* nominal = nullptr;  // null where it did not run there
  const OptimizerRobustness* robust = nullptr;
  // Robust-trained failure rates against nominal-trained ones, Holm over the rows: won when robust
  // training fails less. Only where the optimizer has both.
  std::optional<Comparison> failure_test;
};
struct TrainingComparison {
  const ProblemRobustness* nominal = nullptr;
  const ProblemRobustness* robust = nullptr;
  std::vector<TrainingRow> rows;  // the campaign's order
};
TrainingComparison compare_training(const CampaignData& data, const ProblemRobustness& nominal,
                                    const ProblemRobustness& robust);

}  // namespace quadtune::reports
