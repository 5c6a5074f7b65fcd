#include "quadtune/reports/analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "quadtune/reports/statistics.h"

namespace quadtune::reports {
namespace {

RunHistory history_of(const RunRecord& record, const ProblemCosts& costs) {
  RunHistory run;
  run.improvements = record.history;
  run.evaluations = record.evaluations;
  run.seconds = modelled_run_seconds(record, costs).value_or(record.wall_s);
  return run;
}

AccuracySummary accuracy_of(const std::vector<const RunRecord*>& records,
                            const std::vector<double>& final_j) {
  AccuracySummary a;
  a.runs = records.size();
  a.median = median(final_j);
  a.iqr = interquartile_range(final_j);
  a.best = *std::min_element(final_j.begin(), final_j.end());
  a.worst = *std::max_element(final_j.begin(), final_j.end());
  const auto diverged = std::count_if(records.begin(), records.end(),
                                      [](const RunRecord* r) { return r->diverged(); });
  a.diverged_rate = static_cast<double>(diverged) / static_cast<double>(records.size());
  return a;
}

void compare_with_baseline(ProblemAnalysis& analysis, const AnalysisOptions& options) {
  if (analysis.optimizers.size() < 2) return;
  std::vector<std::string> ran;
  for (const OptimizerResults& o : analysis.optimizers) ran.push_back(o.optimizer);
  std::tie(analysis.baseline, analysis.baseline_reason) =
      choose_baseline(options.baseline, ran, analysis.by_median().front()->optimizer);
  const OptimizerResults* baseline = analysis.find(analysis.baseline);
  std::vector<PairedSamples> tests;
  for (const OptimizerResults& o : analysis.optimizers)
    if (&o != baseline)
      tests.push_back({o.optimizer, baseline->optimizer, o.final_j, baseline->final_j});
  analysis.comparisons = rank_sum_comparisons(tests);
  analysis.floor = rank_sum_floor(tests);
  if (options.all_pairs) {
    std::vector<std::pair<std::string, std::vector<double>>> samples;
    for (const OptimizerResults* o : analysis.by_median())
      samples.emplace_back(o->optimizer, o->final_j);
    analysis.pairs = all_pairs(samples);
  }
}

void set_targets(ProblemAnalysis& analysis, const CampaignData& data,
                 const ReferenceOptima& optima) {
  analysis.reference = optima.find(analysis.problem);
  analysis.target_base = analysis.reference ? analysis.reference->f_ref : analysis.f_star;
  const double base = analysis.target_base;
  const std::string name = analysis.reference ? "f_ref" : "f*";
  for (int k = 0; k < kTargetCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double precision = std::pow(10.0, -k);
    const std::string power = "10^-" + std::to_string(k);
    // Relative targets need a positive base; below that, absolute ones.
    analysis.targets[i] = base > 0 ? base * (1.0 + precision) : base + precision;
    analysis.target_names[i] = base > 0 ? name + "(1+" + power + ")" : name + "+" + power;
  }
  // Below a proven minimum is only rounding (ackley's 0 can come out as -4e-16).
  if (!analysis.reference || analysis.reference->analytic) return;
  for (const RunRecord& r : data.records)
    if (r.problem == analysis.problem && r.best_f && *r.best_f < analysis.reference->f_ref)
      analysis.below_reference.push_back({r.optimizer, r.seed, *r.best_f, r.best_x});
  std::sort(analysis.below_reference.begin(), analysis.below_reference.end(),
            [](const BelowReference& a, const BelowReference& b) { return a.j < b.j; });
}

}  // namespace

double rankable(double final_j) {
  return std::isfinite(final_j) ? final_j : kDivergencePenalty + 2.0;
}

const OptimizerResults* ProblemAnalysis::find(const std::string& optimizer) const {
  for (const OptimizerResults& o : optimizers)
    if (o.optimizer == optimizer) return &o;
  return nullptr;
}

std::vector<const OptimizerResults*> ProblemAnalysis::by_median() const {
  std::vector<const OptimizerResults*> out;
  for (const OptimizerResults& o : optimizers) out.push_back(&o);
  std::stable_sort(out.begin(), out.end(), [](const auto* x, const auto* y) {
    return x->accuracy.median < y->accuracy.median;
  });
  return out;
}

const Comparison* ProblemAnalysis::comparison_of(const std::string& optimizer) const {
  for (const Comparison& c : comparisons)
    if (c.optimizer == optimizer) return &c;
  return nullptr;
}

std::pair<std::string, std::string> choose_baseline(const std::string& requested,
                                                    const std::vector<std::string>& ran,
                                                    const std::string& best_by_median) {
  const auto has = [&](const std::string& name) {
    return std::find(ran.begin(), ran.end(), name) != ran.end();
  };
  if (!requested.empty() && has(requested)) return {requested, "chosen with --baseline"};
  const std::string missing =
      requested.empty() ? "" : requested + " (--baseline) did not run on this problem; ";
  if (has(kPaperOptimizer))
    return {kPaperOptimizer, missing + "the seed paper's optimizer, the default baseline"};
  return {best_by_median, missing + "the lowest median final J, since " +
                              std::string(kPaperOptimizer) + " did not run"};
}

std::string baseline_error(const CampaignData& data, const std::string& requested) {
  if (requested.empty()) return "";
  for (const std::string& o : data.optimizers)
    if (o == requested) return "";
  std::string known;
  for (const std::string& o : data.optimizers) known += (known.empty() ? "" : ", ") + o;
  return "--baseline " + requested + " did not run in this campaign (its optimizers: " + known +
         ")";
}

ProblemAnalysis analyse_problem(const CampaignData& data, const std::string& problem,
                                const AnalysisOptions& options, const ReferenceOptima& optima) {
  if (const std::string error = baseline_error(data, options.baseline); !error.empty())
    throw std::invalid_argument(error);
  ProblemAnalysis analysis;
  analysis.problem = problem;
  analysis.f_star = std::numeric_limits<double>::infinity();
  std::vector<const RunRecord*> all;
  for (const RunRecord& r : data.records)
    if (r.problem == problem) {
      all.push_back(&r);
      if (r.best_f) analysis.f_star = std::min(analysis.f_star, *r.best_f);
      analysis.max_budget = std::max(analysis.max_budget, r.budget);
    }
  set_targets(analysis, data, optima);
  analysis.problem_costs = problem_costs(problem, paths_used(all), options.bench, options.timer);
  analysis.modelled_seconds = !all.empty();
  for (const RunRecord* r : all)
    analysis.modelled_seconds =
        analysis.modelled_seconds && modelled_run_seconds(*r, analysis.problem_costs);

  for (const std::string& optimizer : data.optimizers) {
    const std::vector<const RunRecord*> records = data.runs(optimizer, problem);
    if (records.empty()) continue;
    OptimizerResults o;
    o.optimizer = optimizer;
    for (const RunRecord* r : records) {
      RunHistory run = history_of(*r, analysis.problem_costs);
      // One unit for every run of the problem: modelled seconds only where all runs have them.
      if (!analysis.modelled_seconds) run.seconds = r->wall_s;
      analysis.max_seconds = std::max(analysis.max_seconds, run.seconds);
      o.runs.push_back(std::move(run));
      o.final_j.push_back(rankable(r->final_j()));
      if (!o.best_record || r->final_j() < o.best_record->final_j()) o.best_record = r;
      analysis.max_evaluations = std::max(analysis.max_evaluations, r->evaluations);
    }
    analysis.seeds = std::max(analysis.seeds, records.size());
    o.accuracy = accuracy_of(records, o.final_j);
    for (int k = 0; k < kTargetCount; ++k)
      o.targets[static_cast<std::size_t>(k)] =
          target_outcome(o.runs, analysis.targets[static_cast<std::size_t>(k)]);
    o.ecdf_evaluations = runtime_ecdf(o.runs, analysis.targets, RuntimeUnit::evaluations);
    o.ecdf_seconds = runtime_ecdf(o.runs, analysis.targets, RuntimeUnit::seconds);
    o.cost = optimizer_costs(records, analysis.problem_costs);
    analysis.optimizers.push_back(std::move(o));
  }
  const double grid_end = std::max({1.0, analysis.max_evaluations, analysis.max_budget});
  const std::vector<double> grid = log_grid(grid_end, 10);
  for (OptimizerResults& o : analysis.optimizers) o.convergence = convergence_band(o.runs, grid);
  compare_with_baseline(analysis, options);
  return analysis;
}

std::optional<CrossProblemRanking> rank_across_problems(const std::vector<ProblemAnalysis>& all) {
  if (all.size() < 2) return std::nullopt;
  std::vector<std::string> names;
  for (const OptimizerResults& o : all.front().optimizers) {
    const bool everywhere = std::all_of(all.begin(), all.end(), [&](const ProblemAnalysis& p) {
      return p.find(o.optimizer) != nullptr;
    });
    if (everywhere) names.push_back(o.optimizer);
  }
  if (names.size() < 2) return std::nullopt;
  std::vector<std::vector<double>> blocks;
  for (const ProblemAnalysis& p : all) {
    std::vector<double> block;
    for (const std::string& name : names) block.push_back(p.find(name)->accuracy.median);
    blocks.push_back(std::move(block));
  }
  const FriedmanResult friedman = friedman_test(blocks);
  CrossProblemRanking ranking;
  ranking.statistic = friedman.statistic;
  ranking.p_value = friedman.p_value;
  ranking.problems = friedman.blocks;
  ranking.smallest_p = friedman_smallest_p(friedman.blocks, names.size());
  // Best mean rank first; the campaign's order between equals.
  std::vector<std::size_t> order(names.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return friedman.mean_ranks[a] < friedman.mean_ranks[b];
  });
  for (std::size_t i : order) {
    ranking.optimizers.push_back(names[i]);
    ranking.mean_ranks.push_back(friedman.mean_ranks[i]);
  }
  return ranking;
}

}  // namespace quadtune::reports
