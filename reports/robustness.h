#pragma once

// The numbers of the report's robustness part (docs/model.md section 10, docs/reports.md): per
// problem, the optimizers ranked on the test set over seeds, by the median failure rate over the
// 128 test flights first and then by the median of the survivors' mean J, each with a rank-sum
// test against the problem's baseline, Holm-corrected; per trajectory the failure rate, J, effort
// and saturation; and the training problems (`step` and every `robust:...` problem) judged on the
// same test set side by side.

#include <optional>
#include <string>
#include <vector>

#include "quadtune/reports/campaign_data.h"
#include "quadtune/reports/significance.h"
#include "quadtune/reports/statistics.h"

namespace quadtune::reports {

// The nominal training problem; every problem named robust:... is a robust one.
inline constexpr const char* kNominalProblem = "step";
bool is_robust_problem(const std::string& problem);
// The problems the training comparison sets side by side: step and the robust ones.
bool is_training_problem(const std::string& problem);

// The median (type 7, as reports/statistics.h) with a null (no survivor) ranking after every
// number (docs/cli.md, result record): nullopt where the median reaches a null; nullopt when empty.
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
  Interval failure_interval;            // a bootstrap interval of the median over the seeds
  std::optional<double> median_mean_j;  // nulls last
  unsigned long long failures = 0, flights = 0;  // summed over the seeds
  std::vector<TrajectoryRobustness> trajectories;
  // Against the baseline (absent for it): lower is a win.
  std::optional<Comparison> failure_test, mean_j_test;
};

struct ProblemRobustness {
  std::string problem;
  std::vector<OptimizerRobustness> ranked;  // rank 1 (the leader) first
  std::vector<std::string> trajectories;    // every trajectory a record holds, in its order
  std::size_t records = 0;                  // records of the problem with held_out
  std::size_t without_held_out = 0;         // records of the problem without it (not counted)
  std::string baseline;                     // what every other optimizer is tested against
  SignificanceFloor floor;                  // what those tests can show
  // The test set as the first record names it (every record of a campaign flies the same one).
  std::string distribution;
  unsigned long long set_seed = 0, variants = 0;

  const OptimizerRobustness* find(const std::string& optimizer) const;
};

// The ranking as docs/model.md section 10 orders it: the median failure rate, then the median mean
// J (a null after every number), then the campaign's order.
bool ranks_before(const OptimizerRobustness& a, const OptimizerRobustness& b);

// nullopt when no record of `problem` holds held_out (an older campaign, or not a quadrotor one).
// The tests are against `baseline` where it has held_out records, else against the leader.
std::optional<ProblemRobustness> analyse_robustness(const CampaignData& data,
                                                    const std::string& problem,
                                                    const std::string& baseline = "");

// One training problem's gains over every optimizer and seed, on the test set.
struct PooledTrajectory {
  std::string trajectory;
  double mean_failure_rate = 0.0;       // over the records
  Interval failure_interval;            // bootstrap over the records
  std::optional<double> median_mean_j;  // the survivors' mean J, median over records, nulls last
};
struct TrainingProblem {
  const ProblemRobustness* robustness = nullptr;
  std::vector<double> failure_rates;  // every record's, over its 128 flights
  double mean_failure_rate = 0.0;
  Interval failure_interval;
  std::optional<double> median_mean_j;
  std::vector<PooledTrajectory> trajectories;
};
// Each optimizer's gains from each training problem: one entry per problem (null where it did not
// run there), and the rank-sum tests of its failure rates between every pair of problems.
struct TrainingRow {
  std::string optimizer;
  std::vector<const OptimizerRobustness*> by_problem;
  std::vector<Comparison> tests;  // Comparison::optimizer and ::against name the problems
};
struct TrainingComparison {
  std::vector<TrainingProblem> problems;  // step first where present, then the robust ones
  std::vector<Comparison> pooled_tests;   // every pair of problems, on all records; Holm
  SignificanceFloor pooled_floor;
  std::vector<TrainingRow> rows;  // the campaign's order; Holm over every row's tests together
  SignificanceFloor row_floor;
};
// nullopt with fewer than two training problems among `robustness`.
std::optional<TrainingComparison> compare_training(
    const CampaignData& data, const std::vector<const ProblemRobustness*>& robustness);

}  // namespace quadtune::reports
