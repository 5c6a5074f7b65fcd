#include "reports/tables.h"

#include <cmath>

#include "reports/format.h"

namespace quadtune::reports {
namespace {

bool benchmarked(const ProblemAnalysis& analysis, const BenchmarkFile* bench) {
  return bench && analysis.problem == kBenchmarkedProblem;
}

std::string optional_seconds(const std::optional<double>& seconds) {
  return seconds ? format_seconds(*seconds) : "not measured";
}

std::string trace_cell(const FlightTrace& trace) {
  if (trace.diverged)
    return "DIVERGED at t = " + format_number(trace.failure_time, 3) + " s (J " +
           format_number(trace.j, 7) + ")";
  return format_j(trace.j);
}

}  // namespace

std::string reference_sentence(const ProblemAnalysis& a) {
  if (!a.reference)
    return "f* = " + format_number(a.f_star, 6) + " the best J in the campaign on this problem (" +
           std::string(kReferenceOptimaFile) + " lists no reference optimum for it).";
  const ReferenceOptimum& r = *a.reference;
  return "f_ref = " + format_number(r.f_ref, 6) + " the problem's " +
         (r.analytic ? "exact minimum" : "best J known") + ", from " + kReferenceOptimaFile +
         " (how it was found: " + r.found_by +
         "), not the campaign's own best (f* = " + format_number(a.f_star, 6) +
         "), so that targets do not move when optimizers are added.";
}

std::string verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::won:
      return "won";
    case Verdict::lost:
      return "lost";
    case Verdict::tie:
      return "tie";
  }
  return "tie";
}

std::vector<EvaluationCost> evaluation_costs(const ProblemAnalysis& analysis,
                                             const BenchmarkFile* bench) {
  // One source for all, so that the costs compare: the benchmark only where it measured every
  // optimizer of the problem.
  std::vector<EvaluationCost> from_records, from_benchmark;
  for (const OptimizerResults& o : analysis.optimizers) {
    from_records.push_back({o.optimizer, o.cost.median_evaluation_s, false});
    if (benchmarked(analysis, bench))
      if (const auto s = bench->tune_seconds_per_evaluation(o.optimizer))
        from_benchmark.push_back({o.optimizer, *s, true});
  }
  return from_benchmark.size() == from_records.size() ? from_benchmark : from_records;
}

Table accuracy_table(const ProblemAnalysis& a) {
  Table t;
  t.caption = "Final J over seeds (lower is better); a best point is diverged at J >= " +
              format_number(kDivergencePenalty) + " (MODEL.md section 7) or without a finite J.";
  t.header = {"optimizer", "runs", "median J", "IQR", "best J", "worst J", "diverged best points"};
  for (const OptimizerResults& o : a.optimizers) {
    const AccuracySummary& s = o.accuracy;
    t.rows.push_back({o.optimizer, std::to_string(s.runs), format_j(s.median), format_number(s.iqr),
                      format_j(s.best), format_j(s.worst), format_percent(s.diverged_rate)});
  }
  return t;
}

Table target_table(const ProblemAnalysis& a) {
  Table t;
  t.caption =
      "Success rate and ERT (COCO: evaluations of all runs until their hit or their end, "
      "over the successes) for each target, " +
      reference_sentence(a);
  t.header = {"optimizer"};
  for (int k = 0; k < kTargetCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const std::string name = a.target_names[i] + " = " + format_number(a.targets[i], 5);
    t.header.push_back(name + ": success");
    t.header.push_back(name + ": ERT (evaluations)");
  }
  for (const OptimizerResults& o : a.optimizers) {
    std::vector<std::string> row = {o.optimizer};
    for (const TargetOutcome& outcome : o.targets) {
      row.push_back(std::to_string(outcome.successes) + "/" + std::to_string(outcome.runs));
      row.push_back(std::isfinite(outcome.ert) ? format_number(outcome.ert, 4) : "inf");
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

Table comparison_table(const ProblemAnalysis& a) {
  Table t;
  t.caption = std::string("Two-sided Mann-Whitney rank-sum test of final J against ") +
              kReferenceOptimizer + ", Holm-corrected over the optimizers; won/lost at " +
              format_number(kSignificance) + " after correction, otherwise tie.";
  t.header = {"optimizer", "median J", std::string(kReferenceOptimizer) + " median J", "U",
              "p",         "p (Holm)", std::string("vs ") + kReferenceOptimizer};
  const OptimizerResults* reference = a.find(kReferenceOptimizer);
  for (const Comparison& c : a.comparisons)
    t.rows.push_back({c.optimizer, format_j(a.find(c.optimizer)->accuracy.median),
                      format_j(reference->accuracy.median), format_number(c.u), format_p(c.p_value),
                      format_p(c.p_holm), verdict_name(c.verdict)});
  return t;
}

Table cost_table(const ProblemAnalysis& a, const BenchmarkFile* bench) {
  Table t;
  const bool with_bench = benchmarked(a, bench);
  t.caption = "Wall time from the records (median over seeds)";
  t.header = {"optimizer", "mean evaluations", "per run (records)", "per evaluation (records)"};
  if (with_bench) {
    t.caption += "; and from Google Benchmark (" + bench->path +
                 "): BM_TuneStep, one run on step, and BM_OptimizerOverhead less "
                 "BM_Sphere12Objective, the optimizer's own cost per evaluation";
    t.header.insert(t.header.end(),
                    {"per run (benchmark)", "evaluations (benchmark)", "per evaluation (benchmark)",
                     "optimizer overhead per evaluation"});
  }
  t.caption += ".";
  for (const OptimizerResults& o : a.optimizers) {
    std::vector<std::string> row = {o.optimizer, format_number(o.cost.mean_evaluations, 5),
                                    format_seconds(o.cost.median_run_s),
                                    format_seconds(o.cost.median_evaluation_s)};
    if (with_bench) {
      const auto evaluations = bench->tune_evaluations(o.optimizer);
      row.insert(row.end(),
                 {optional_seconds(bench->tune_seconds_per_run(o.optimizer)),
                  evaluations ? format_number(*evaluations, 5) : "not measured",
                  optional_seconds(bench->tune_seconds_per_evaluation(o.optimizer)),
                  optional_seconds(bench->overhead_seconds_per_evaluation(o.optimizer))});
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

Table generalisation_table(const ProblemFlights& flights) {
  Table t;
  t.caption =
      "J = J_x + J_y + J_z + J_psi of each optimizer's best gains (its best record over "
      "seeds) and of the paper's gains; a diverged flight is marked DIVERGED with the "
      "time it failed.";
  t.header = {"gains", "seed"};
  for (const std::string& s : kGeneralisationTrajectories) t.header.push_back("J on " + s);
  t.header.push_back("held-out sum (figure8 + helix + square)");
  for (const FlownGains& f : flights.flown) {
    std::vector<std::string> row = {f.label, f.paper ? "-" : std::to_string(f.seed)};
    for (const std::string& s : kGeneralisationTrajectories)
      row.push_back(trace_cell(f.traces.at(s)));
    row.push_back(format_j(f.held_out_j()));
    t.rows.push_back(std::move(row));
  }
  return t;
}

Table ranking_table(const CrossProblemRanking& ranking) {
  Table t;
  t.caption = "Friedman test over " + std::to_string(ranking.problems) +
              " problems on the median final J: chi-square " + format_number(ranking.statistic) +
              ", p = " + format_p(ranking.p_value) + " (rank 1 is the lowest J).";
  t.header = {"optimizer", "mean rank"};
  for (std::size_t i = 0; i < ranking.optimizers.size(); ++i)
    t.rows.push_back({ranking.optimizers[i], format_number(ranking.mean_ranks[i], 3)});
  return t;
}

}  // namespace quadtune::reports
