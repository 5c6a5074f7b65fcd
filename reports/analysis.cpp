#include "reports/analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reports/statistics.h"

namespace quadtune::reports {
namespace {

RunHistory history_of(const RunRecord& record) {
  RunHistory run;
  run.improvements = record.history;
  run.evaluations = record.evaluations;
  run.seconds = record.wall_s;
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

CostSummary cost_of(const std::vector<const RunRecord*>& records) {
  std::vector<double> run_s, evaluation_s;
  double evaluations = 0.0;
  for (const RunRecord* r : records) {
    run_s.push_back(r->wall_s);
    if (r->evaluations > 0) evaluation_s.push_back(r->wall_s / r->evaluations);
    evaluations += r->evaluations;
  }
  CostSummary c;
  c.median_run_s = median(run_s);
  c.median_evaluation_s = evaluation_s.empty() ? 0.0 : median(evaluation_s);
  c.mean_evaluations = evaluations / static_cast<double>(records.size());
  return c;
}

void compare_with_reference(ProblemAnalysis& analysis) {
  const OptimizerResults* reference = analysis.find(kReferenceOptimizer);
  analysis.has_reference = reference != nullptr;
  if (!reference) return;
  std::vector<PairedSamples> tests;
  for (const OptimizerResults& o : analysis.optimizers)
    if (o.optimizer != kReferenceOptimizer)
      tests.push_back({o.optimizer, o.final_j, reference->final_j});
  analysis.comparisons = rank_sum_comparisons(tests);
}

}  // namespace

std::vector<Comparison> rank_sum_comparisons(const std::vector<PairedSamples>& tests) {
  std::vector<Comparison> out;
  std::vector<double> p_values;
  for (const PairedSamples& t : tests) {
    const RankSumResult test = rank_sum_test(t.a, t.b);
    Comparison c;
    c.optimizer = t.name;
    c.u = test.u;
    c.p_value = test.p_value;
    c.verdict = test.direction < 0   ? Verdict::won
                : test.direction > 0 ? Verdict::lost
                                     : Verdict::tie;
    out.push_back(c);
    p_values.push_back(test.p_value);
  }
  const std::vector<double> adjusted = holm_adjust(p_values);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].p_holm = adjusted[i];
    if (out[i].p_holm >= kSignificance) out[i].verdict = Verdict::tie;
  }
  return out;
}

double rankable(double final_j) {
  return std::isfinite(final_j) ? final_j : kDivergencePenalty + 2.0;
}

const OptimizerResults* ProblemAnalysis::find(const std::string& optimizer) const {
  for (const OptimizerResults& o : optimizers)
    if (o.optimizer == optimizer) return &o;
  return nullptr;
}

namespace {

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

ProblemAnalysis analyse_problem(const CampaignData& data, const std::string& problem,
                                const ReferenceOptima& optima) {
  ProblemAnalysis analysis;
  analysis.problem = problem;
  analysis.f_star = std::numeric_limits<double>::infinity();
  for (const RunRecord& r : data.records)
    if (r.problem == problem && r.best_f) analysis.f_star = std::min(analysis.f_star, *r.best_f);
  set_targets(analysis, data, optima);

  for (const std::string& optimizer : data.optimizers) {
    const std::vector<const RunRecord*> records = data.runs(optimizer, problem);
    if (records.empty()) continue;
    OptimizerResults o;
    o.optimizer = optimizer;
    for (const RunRecord* r : records) {
      o.runs.push_back(history_of(*r));
      o.final_j.push_back(rankable(r->final_j()));
      if (!o.best_record || r->final_j() < o.best_record->final_j()) o.best_record = r;
      analysis.max_evaluations = std::max(analysis.max_evaluations, r->evaluations);
      analysis.max_seconds = std::max(analysis.max_seconds, r->wall_s);
    }
    o.accuracy = accuracy_of(records, o.final_j);
    for (int k = 0; k < kTargetCount; ++k)
      o.targets[static_cast<std::size_t>(k)] =
          target_outcome(o.runs, analysis.targets[static_cast<std::size_t>(k)]);
    o.ecdf_evaluations = runtime_ecdf(o.runs, analysis.targets, RuntimeUnit::evaluations);
    o.ecdf_seconds = runtime_ecdf(o.runs, analysis.targets, RuntimeUnit::seconds);
    o.cost = cost_of(records);
    analysis.optimizers.push_back(std::move(o));
  }
  const std::vector<double> grid = log_grid(std::max(1.0, analysis.max_evaluations), 10);
  for (OptimizerResults& o : analysis.optimizers) o.convergence = convergence_band(o.runs, grid);
  compare_with_reference(analysis);
  return analysis;
}

std::optional<CrossProblemRanking> rank_across_problems(const std::vector<ProblemAnalysis>& all) {
  if (all.size() < 2) return std::nullopt;
  CrossProblemRanking ranking;
  for (const OptimizerResults& o : all.front().optimizers) {
    const bool everywhere = std::all_of(all.begin(), all.end(), [&](const ProblemAnalysis& p) {
      return p.find(o.optimizer) != nullptr;
    });
    if (everywhere) ranking.optimizers.push_back(o.optimizer);
  }
  if (ranking.optimizers.size() < 2) return std::nullopt;
  std::vector<std::vector<double>> blocks;
  for (const ProblemAnalysis& p : all) {
    std::vector<double> block;
    for (const std::string& name : ranking.optimizers)
      block.push_back(p.find(name)->accuracy.median);
    blocks.push_back(std::move(block));
  }
  const FriedmanResult friedman = friedman_test(blocks);
  ranking.mean_ranks = friedman.mean_ranks;
  ranking.statistic = friedman.statistic;
  ranking.p_value = friedman.p_value;
  ranking.problems = friedman.blocks;
  return ranking;
}

}  // namespace quadtune::reports
