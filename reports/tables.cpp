#include "quadtune/reports/tables.h"

#include <algorithm>
#include <cmath>

#include "quadtune/reports/format.h"

namespace quadtune::reports {
namespace {

std::string trace_cell(const FlightTrace& trace) {
  if (trace.diverged)
    return "DIVERGED at t = " + format_number(trace.failure_time, 3) + " s (J " +
           format_number(trace.j, 7) + ")";
  return format_j(trace.j);
}

std::string optional_seconds(const std::optional<double>& seconds, const std::string& none) {
  return seconds ? format_seconds(*seconds) : none;
}

// "100% scalar", "92% batch, 8% scalar": the shares of the paths that carried points.
std::string paths_cell(const OptimizerCosts& c) {
  std::vector<std::pair<double, std::string>> shares = {
      {c.scalar_share, "scalar"}, {c.batch_share, "batch"}, {c.derivative_share, "derivatives"}};
  std::stable_sort(shares.begin(), shares.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string out;
  for (const auto& [share, name] : shares)
    if (share > 0) out += (out.empty() ? "" : ", ") + format_percent(share) + " " + name;
  return out.empty() ? "not recorded" : out;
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

void drop_empty_columns(Table& t, const std::vector<std::string>& empty) {
  std::vector<bool> keep(t.header.size(), true);
  std::vector<std::string> dropped;
  for (std::size_t c = 1; c < t.header.size(); ++c) {
    bool all_empty = !t.rows.empty();
    for (const auto& row : t.rows)
      all_empty = all_empty && c < row.size() &&
                  std::find(empty.begin(), empty.end(), row[c]) != empty.end();
    if (all_empty) {
      keep[c] = false;
      dropped.push_back(t.header[c] + " (" + t.rows.front()[c] + ")");
    }
  }
  if (dropped.empty()) return;
  const auto filter = [&keep](std::vector<std::string>& cells) {
    std::vector<std::string> kept;
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (c >= keep.size() || keep[c]) kept.push_back(std::move(cells[c]));
    cells = std::move(kept);
  };
  filter(t.header);
  for (auto& row : t.rows) filter(row);
  std::string list;
  for (std::size_t i = 0; i < dropped.size(); ++i) list += (i ? "; " : "") + dropped[i];
  t.caption += " Left out, the same in every row: " + list + ".";
}

void drop_empty_rows(Table& t, const std::vector<std::string>& empty) {
  std::vector<std::vector<std::string>> kept;
  std::vector<std::string> dropped;
  for (auto& row : t.rows) {
    bool all_empty = row.size() > 1;
    for (std::size_t c = 1; c < row.size(); ++c)
      all_empty = all_empty && std::find(empty.begin(), empty.end(), row[c]) != empty.end();
    if (all_empty)
      dropped.push_back(row.front());
    else
      kept.push_back(std::move(row));
  }
  t.rows = std::move(kept);
  if (dropped.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < dropped.size(); ++i) list += (i ? ", " : "") + dropped[i];
  t.caption += std::string(" Rows left out, ") + empty.front() + " in every column: " + list + ".";
}

Table accuracy_table(const ProblemAnalysis& a) {
  Table t;
  t.caption = "Final J over seeds (lower is better), by median; a best point is diverged at J >= " +
              format_number(kDivergencePenalty) +
              " (docs/model.md section 7) or without a finite J.";
  t.header = {"optimizer", "runs", "median J", "IQR", "best J", "worst J", "diverged best points"};
  for (const OptimizerResults* o : a.by_median()) {
    const AccuracySummary& s = o->accuracy;
    t.rows.push_back({o->optimizer, std::to_string(s.runs), format_j(s.median),
                      format_number(s.iqr), format_j(s.best), format_j(s.worst),
                      format_percent(s.diverged_rate)});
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
  for (const OptimizerResults* o : a.by_median()) {
    std::vector<std::string> row = {o->optimizer};
    for (const TargetOutcome& outcome : o->targets) {
      row.push_back(std::to_string(outcome.successes) + "/" + std::to_string(outcome.runs));
      row.push_back(std::isfinite(outcome.ert) ? format_number(outcome.ert, 4) : "inf");
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

Table comparison_table(const ProblemAnalysis& a) {
  Table t;
  const std::string& b = a.baseline;
  t.caption = "Two-sided Mann-Whitney rank-sum test of each optimizer's final J against " + b +
              " (" + a.baseline_reason + "), Holm-corrected over the " +
              std::to_string(a.comparisons.size()) +
              " comparisons; exact for up to 50 seeds, ties included. Lower or higher at " +
              format_number(kSignificance) + " after the correction, otherwise not significant.";
  t.header = {"optimizer", "seeds", "median J", b + " median J",
              "U",         "p",     "p (Holm)", "against " + b};
  const OptimizerResults* baseline = a.find(b);
  for (const OptimizerResults* o : a.by_median()) {
    const Comparison* c = a.comparison_of(o->optimizer);
    if (!c) continue;
    t.rows.push_back({o->optimizer, std::to_string(o->accuracy.runs), format_j(o->accuracy.median),
                      format_j(baseline->accuracy.median), format_number(c->u),
                      format_p(c->p_value), format_p(c->p_holm), verdict_name(c->verdict)});
  }
  return t;
}

Table pairwise_table(const PairwiseMatrix& m, const std::string& what) {
  Table t;
  t.caption = "Every pair, " + what +
              ": the row's optimizer against the column's, two-sided rank-sum test, "
              "Holm-corrected over all " +
              std::to_string(m.names.size() * (m.names.size() - 1) / 2) +
              " pairs. < the row is significantly lower (better) at " +
              format_number(kSignificance) +
              ", > significantly higher, . not significant. "
              "Columns are numbered as the rows.";
  t.header = {"optimizer"};
  for (std::size_t j = 0; j < m.names.size(); ++j) t.header.push_back(std::to_string(j + 1));
  for (std::size_t i = 0; i < m.names.size(); ++i) {
    std::vector<std::string> row = {std::to_string(i + 1) + " " + m.names[i]};
    for (std::size_t j = 0; j < m.names.size(); ++j) {
      const std::optional<Comparison>& c = m.cells[i][j];
      row.push_back(!c                            ? ""
                    : c->verdict == Verdict::won  ? "<"
                    : c->verdict == Verdict::lost ? ">"
                                                  : ".");
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string problem_cost_note(const ProblemCosts& c) {
  std::vector<std::string> parts;
  const PathSeconds& s = c.seconds;
  if (s.objective) parts.push_back("scalar path " + format_seconds(*s.objective));
  if (s.batch)
    parts.push_back("batch path " + format_seconds(*s.batch) + " per point (" +
                    std::to_string(s.batch_points) + " points a call)");
  if (s.residual_jacobian)
    parts.push_back("residual Jacobian " + format_seconds(*s.residual_jacobian));
  if (s.gradient) parts.push_back("gradient " + format_seconds(*s.gradient));
  std::string out = "The problem's own cost per evaluation on " + c.problem + ": ";
  if (parts.empty()) {
    out += "not known";
  } else {
    for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? ", " : "") + parts[i];
  }
  if (!c.sources.empty()) {
    out += " (";
    for (std::size_t i = 0; i < c.sources.size(); ++i) out += (i ? "; " : "") + c.sources[i];
    out += ")";
  }
  if (!c.missing.empty()) out += "; " + c.missing;
  return out + ".";
}

Table cost_table(const ProblemAnalysis& a) {
  Table t;
  t.caption =
      "What a run costs, by parts that belong to it: the optimizer's own CPU time outside "
      "evaluations per evaluation (the records' cost field, thread CPU time, median over seeds), "
      "and the problem's own cost per evaluation on the paths the optimizer used (see the note), "
      "which add up to the cost per run (median over seeds). Wall time per run is context only: "
      "it depends on what else the campaign ran beside the cell (lane sharing, other problems' "
      "cells on the same cores).";
  t.header = {"optimizer",
              "evaluations (mean)",
              "paths",
              "optimizer overhead per evaluation",
              "problem per evaluation",
              "cost per run",
              "wall time per run (context)"};
  std::vector<const OptimizerResults*> order = a.by_median();
  std::stable_sort(order.begin(), order.end(), [](const auto* x, const auto* y) {
    const auto& a = x->cost.per_run_s;
    const auto& b = y->cost.per_run_s;
    return a && (!b || *a < *b);
  });
  for (const OptimizerResults* o : order) {
    const OptimizerCosts& c = o->cost;
    t.rows.push_back({o->optimizer, format_number(c.mean_evaluations, 5), paths_cell(c),
                      optional_seconds(c.overhead_per_evaluation_s, "not recorded"),
                      optional_seconds(c.problem_per_evaluation_s, "not known"),
                      optional_seconds(c.per_run_s, "not known"), format_seconds(c.median_wall_s)});
  }
  return t;
}

Table nominal_flights_table(const ProblemFlights& flights) {
  Table t;
  t.caption =
      "The paper's trajectories, flown once, nominally (no variant of the test set): J = J_x + "
      "J_y + J_z + J_psi of each optimizer's best gains (its best record over seeds) and of the "
      "paper's gains; a diverged flight is marked DIVERGED with the time it failed.";
  t.header = {"gains", "seed"};
  for (const std::string& s : kGeneralisationTrajectories) t.header.push_back("J on " + s);
  t.header.push_back("sum over figure8, helix and square");
  for (const FlownGains& f : flights.flown) {
    std::vector<std::string> row = {f.label, f.paper ? "-" : std::to_string(f.seed)};
    for (const std::string& s : kGeneralisationTrajectories)
      row.push_back(trace_cell(f.traces.at(s)));
    row.push_back(format_j(f.paper_trajectories_j()));
    t.rows.push_back(std::move(row));
  }
  return t;
}

Table ranking_table(const CrossProblemRanking& ranking) {
  Table t;
  t.caption = "Friedman test over " + std::to_string(ranking.problems) +
              " problems on the median final J: chi-square " + format_number(ranking.statistic) +
              ", " + p_in_words(ranking.p_value) +
              ". Mean rank 1 is the lowest J on every problem, " +
              std::to_string(ranking.optimizers.size()) + " the highest.";
  t.header = {"rank", "optimizer", "mean rank"};
  for (std::size_t i = 0; i < ranking.optimizers.size(); ++i)
    t.rows.push_back(
        {std::to_string(i + 1), ranking.optimizers[i], format_number(ranking.mean_ranks[i], 3)});
  return t;
}

}  // namespace quadtune::reports
