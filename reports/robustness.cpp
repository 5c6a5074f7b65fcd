#include "quadtune/reports/robustness.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "quadtune/reports/statistics.h"

namespace quadtune::reports {
namespace {

// A null as the rank-sum tests see it: after every number (the tests use ranks only).
std::vector<double> nulls_as_infinity(const std::vector<std::optional<double>>& values) {
  std::vector<double> out;
  for (const std::optional<double>& v : values)
    out.push_back(v ? *v : std::numeric_limits<double>::infinity());
  return out;
}

TrajectoryRobustness trajectory_over_seeds(const std::string& name,
                                           const std::vector<const RunRecord*>& records) {
  TrajectoryRobustness t;
  t.trajectory = name;
  std::vector<double> rates;
  std::vector<std::optional<double>> mean_j, cvar_j, effort, saturation;
  for (const RunRecord* r : records) {
    const HeldOutTrajectory* h = r->held_out->find(name);
    if (!h) continue;  // the test set of an older or newer writer: over the records that fly it
    rates.push_back(h->failure_rate);
    t.failures += h->failures;
    t.flights += h->flights;
    mean_j.push_back(h->mean_j);
    cvar_j.push_back(h->cvar_j);
    effort.push_back(h->mean_effort);
    saturation.push_back(h->mean_saturation);
  }
  t.median_failure_rate = median(rates);
  t.median_mean_j = median_nulls_last(mean_j);
  t.median_cvar_j = median_nulls_last(cvar_j);
  t.median_effort = median_of_present(effort);
  t.median_saturation = median_of_present(saturation);
  return t;
}

// The failure rates' two-sided tests and the survivors' mean J's against the baseline, Holm over
// the optimizers, one family per criterion.
void compare_with_baseline(ProblemRobustness& p, const std::string& requested) {
  const OptimizerRobustness* baseline = p.find(requested);
  if (!baseline) baseline = &p.ranked.front();
  p.baseline = baseline->optimizer;
  std::vector<PairedSamples> failures, mean_j;
  std::vector<OptimizerRobustness*> tested;
  for (OptimizerRobustness& o : p.ranked) {
    if (&o == baseline) continue;
    failures.push_back({o.optimizer, p.baseline, o.failure_rates, baseline->failure_rates});
    mean_j.push_back({o.optimizer, p.baseline, nulls_as_infinity(o.mean_j),
                      nulls_as_infinity(baseline->mean_j)});
    tested.push_back(&o);
  }
  p.floor = rank_sum_floor(failures);
  const std::vector<Comparison> f = rank_sum_comparisons(failures);
  const std::vector<Comparison> j = rank_sum_comparisons(mean_j);
  for (std::size_t i = 0; i < tested.size(); ++i) {
    tested[i]->failure_test = f[i];
    tested[i]->mean_j_test = j[i];
  }
}

Interval median_interval(const std::vector<double>& values) {
  return bootstrap_interval(values, [](std::span<const double> v) { return median(v); });
}

Interval mean_interval(const std::vector<double>& values) {
  return bootstrap_interval(values, [](std::span<const double> v) { return mean(v); });
}

TrainingProblem pooled(const CampaignData& data, const ProblemRobustness& r) {
  TrainingProblem t;
  t.robustness = &r;
  std::vector<std::optional<double>> mean_j;
  for (const OptimizerRobustness& o : r.ranked) {
    t.failure_rates.insert(t.failure_rates.end(), o.failure_rates.begin(), o.failure_rates.end());
    mean_j.insert(mean_j.end(), o.mean_j.begin(), o.mean_j.end());
  }
  t.mean_failure_rate = mean(t.failure_rates);
  t.failure_interval = mean_interval(t.failure_rates);
  t.median_mean_j = median_nulls_last(mean_j);
  for (const std::string& name : r.trajectories) {
    PooledTrajectory x;
    x.trajectory = name;
    std::vector<double> rates;
    std::vector<std::optional<double>> js;
    for (const RunRecord& record : data.records)
      if (record.problem == r.problem && record.held_out)
        if (const HeldOutTrajectory* h = record.held_out->find(name)) {
          rates.push_back(h->failure_rate);
          js.push_back(h->mean_j);
        }
    if (rates.empty()) continue;
    x.mean_failure_rate = mean(rates);
    x.failure_interval = mean_interval(rates);
    x.median_mean_j = median_nulls_last(js);
    t.trajectories.push_back(std::move(x));
  }
  return t;
}

}  // namespace

std::optional<double> median_nulls_last(const std::vector<std::optional<double>>& values) {
  std::vector<double> numbers;
  for (const std::optional<double>& v : values)
    if (v) numbers.push_back(*v);
  if (values.empty()) return std::nullopt;
  std::sort(numbers.begin(), numbers.end());
  // Type 7: between order statistics floor(h) and ceil(h), h = (n - 1) / 2, 0-based; the nulls
  // sit after every number, so a median that reaches one is null.
  const double h = static_cast<double>(values.size() - 1) / 2.0;
  const auto low = static_cast<std::size_t>(std::floor(h));
  const auto high = static_cast<std::size_t>(std::ceil(h));
  if (high >= numbers.size()) return std::nullopt;
  return numbers[low] + (h - static_cast<double>(low)) * (numbers[high] - numbers[low]);
}

std::optional<double> median_of_present(const std::vector<std::optional<double>>& values) {
  std::vector<double> numbers;
  for (const std::optional<double>& v : values)
    if (v) numbers.push_back(*v);
  if (numbers.empty()) return std::nullopt;
  return median(numbers);
}

const OptimizerRobustness* ProblemRobustness::find(const std::string& optimizer) const {
  for (const OptimizerRobustness& o : ranked)
    if (o.optimizer == optimizer) return &o;
  return nullptr;
}

bool ranks_before(const OptimizerRobustness& a, const OptimizerRobustness& b) {
  if (a.median_failure_rate != b.median_failure_rate)
    return a.median_failure_rate < b.median_failure_rate;
  if (a.median_mean_j && b.median_mean_j) return *a.median_mean_j < *b.median_mean_j;
  return a.median_mean_j.has_value() && !b.median_mean_j.has_value();
}

bool is_robust_problem(const std::string& problem) {
  return problem.rfind("robust:", 0) == 0;
}

bool is_training_problem(const std::string& problem) {
  return problem == kNominalProblem || is_robust_problem(problem);
}

std::optional<ProblemRobustness> analyse_robustness(const CampaignData& data,
                                                    const std::string& problem,
                                                    const std::string& baseline) {
  ProblemRobustness p;
  p.problem = problem;
  for (const std::string& optimizer : data.optimizers) {
    std::vector<const RunRecord*> records;
    for (const RunRecord* r : data.runs(optimizer, problem)) {
      if (r->held_out)
        records.push_back(r);
      else
        ++p.without_held_out;
    }
    if (records.empty()) continue;
    OptimizerRobustness o;
    o.optimizer = optimizer;
    if (p.ranked.empty()) {
      p.distribution = records.front()->held_out->distribution;
      p.set_seed = records.front()->held_out->set_seed;
      p.variants = records.front()->held_out->variants;
    }
    for (const RunRecord* r : records) {
      o.seeds.push_back(r->seed);
      o.failure_rates.push_back(r->held_out->failure_rate);
      o.mean_j.push_back(r->held_out->mean_j);
      o.failures += r->held_out->failures;
      o.flights += r->held_out->flights;
      for (const HeldOutTrajectory& t : r->held_out->trajectories)
        if (std::find(p.trajectories.begin(), p.trajectories.end(), t.name) == p.trajectories.end())
          p.trajectories.push_back(t.name);
    }
    o.median_failure_rate = median(o.failure_rates);
    o.median_mean_j = median_nulls_last(o.mean_j);
    p.records += records.size();
    p.ranked.push_back(std::move(o));
  }
  if (p.ranked.empty()) return std::nullopt;
  for (OptimizerRobustness& o : p.ranked) {
    std::vector<const RunRecord*> records;
    for (const RunRecord* r : data.runs(o.optimizer, problem))
      if (r->held_out) records.push_back(r);
    for (const std::string& t : p.trajectories)
      o.trajectories.push_back(trajectory_over_seeds(t, records));
  }
  std::stable_sort(p.ranked.begin(), p.ranked.end(), ranks_before);
  for (OptimizerRobustness& o : p.ranked) o.failure_interval = median_interval(o.failure_rates);
  compare_with_baseline(p, baseline);
  return p;
}

std::optional<TrainingComparison> compare_training(
    const CampaignData& data, const std::vector<const ProblemRobustness*>& robustness) {
  TrainingComparison c;
  // step first, then the robust problems in the campaign's order.
  for (const ProblemRobustness* r : robustness)
    if (r->problem == kNominalProblem) c.problems.push_back(pooled(data, *r));
  for (const ProblemRobustness* r : robustness)
    if (is_robust_problem(r->problem)) c.problems.push_back(pooled(data, *r));
  if (c.problems.size() < 2) return std::nullopt;
  const std::size_t n = c.problems.size();
  std::vector<PairedSamples> pooled_tests;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      pooled_tests.push_back({c.problems[j].robustness->problem, c.problems[i].robustness->problem,
                              c.problems[j].failure_rates, c.problems[i].failure_rates});
  c.pooled_tests = rank_sum_comparisons(pooled_tests);
  c.pooled_floor = rank_sum_floor(pooled_tests);

  std::vector<PairedSamples> row_tests;
  std::vector<std::size_t> row_of;
  for (const std::string& optimizer : data.optimizers) {
    TrainingRow row;
    row.optimizer = optimizer;
    bool any = false;
    for (const TrainingProblem& t : c.problems) {
      row.by_problem.push_back(t.robustness->find(optimizer));
      any = any || row.by_problem.back();
    }
    if (!any) continue;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (row.by_problem[i] && row.by_problem[j]) {
          row_tests.push_back({c.problems[j].robustness->problem, c.problems[i].robustness->problem,
                               row.by_problem[j]->failure_rates, row.by_problem[i]->failure_rates});
          row_of.push_back(c.rows.size());
        }
    c.rows.push_back(std::move(row));
  }
  c.row_floor = rank_sum_floor(row_tests);
  const std::vector<Comparison> results = rank_sum_comparisons(row_tests);
  for (std::size_t k = 0; k < results.size(); ++k) c.rows[row_of[k]].tests.push_back(results[k]);
  return c;
}

}  // namespace quadtune::reports
