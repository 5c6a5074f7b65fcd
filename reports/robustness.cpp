#include "reports/robustness.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reports/statistics.h"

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

// Sets each optimizer's tests against kReferenceOptimizer, Holm over the optimizers, one family
// per criterion.
void compare_with_reference(ProblemRobustness& p) {
  const OptimizerRobustness* reference = p.find(kReferenceOptimizer);
  p.has_reference = reference != nullptr;
  if (!reference) return;
  std::vector<PairedSamples> failures, mean_j;
  std::vector<OptimizerRobustness*> tested;
  for (OptimizerRobustness& o : p.ranked) {
    if (o.optimizer == kReferenceOptimizer) continue;
    failures.push_back({o.optimizer, o.failure_rates, reference->failure_rates});
    mean_j.push_back(
        {o.optimizer, nulls_as_infinity(o.mean_j), nulls_as_infinity(reference->mean_j)});
    tested.push_back(&o);
  }
  const std::vector<Comparison> f = rank_sum_comparisons(failures);
  const std::vector<Comparison> j = rank_sum_comparisons(mean_j);
  for (std::size_t i = 0; i < tested.size(); ++i) {
    tested[i]->failure_test = f[i];
    tested[i]->mean_j_test = j[i];
  }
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

std::optional<ProblemRobustness> analyse_robustness(const CampaignData& data,
                                                    const std::string& problem) {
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
  compare_with_reference(p);
  return p;
}

TrainingComparison compare_training(const CampaignData& data, const ProblemRobustness& nominal,
                                    const ProblemRobustness& robust) {
  TrainingComparison c;
  c.nominal = &nominal;
  c.robust = &robust;
  std::vector<PairedSamples> tests;
  std::vector<std::size_t> tested;
  for (const std::string& optimizer : data.optimizers) {
    TrainingRow row;
    row.optimizer = optimizer;
    row.nominal = nominal.find(optimizer);
    row.robust = robust.find(optimizer);
    if (!row.nominal && !row.robust) continue;
    if (row.nominal && row.robust) {
      tests.push_back({optimizer, row.robust->failure_rates, row.nominal->failure_rates});
      tested.push_back(c.rows.size());
    }
    c.rows.push_back(std::move(row));
  }
  const std::vector<Comparison> results = rank_sum_comparisons(tests);
  for (std::size_t i = 0; i < tested.size(); ++i) c.rows[tested[i]].failure_test = results[i];
  return c;
}

}  // namespace quadtune::reports
