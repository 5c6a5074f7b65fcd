#include "quadtune/reports/mo_sections.h"

#include "quadtune/reports/significance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "quadtune/reports/format.h"
#include "quadtune/reports/statistics.h"
#include "quadtune/reports/tables.h"

namespace quadtune::reports {
namespace {

std::string point_label(const std::string& point) {
  if (point == "best_J") return "best J";
  if (point == "best_effort") return "best effort";
  return point;
}

std::string frame_note(const MultiObjectiveAnalysis& a) {
  if (!a.frame)
    return "The records hold no hypervolume frame, so every hypervolume is 0 and the gaps are not "
           "defined.";
  const HypervolumeFrame& f = *a.frame;
  std::string note = "Objectives (" + a.objectives[0] + ", " + a.objectives[1] +
                     "), both minimised. Hypervolumes are normalised as bbob-biobj's: f' = (f - "
                     "ideal) / (nadir - ideal) with ideal (" +
                     format_number(f.ideal[0], 6) + ", " + format_number(f.ideal[1], 6) +
                     ") and nadir (" + format_number(f.nadir[0], 6) + ", " +
                     format_number(f.nadir[1], 6) +
                     "), the reference point the nadir, (1, 1) normalised, so a hypervolume lies "
                     "in [0, 1]; the frame is " +
                     f.source + ". ";
  if (a.reference_is_campaign_best)
    note +=
        "It has no reference front, so the gaps are to the campaign's best final hypervolume, " +
        format_number(a.reference_hypervolume, 6) + ".";
  else
    note += "The gaps are to the reference front's hypervolume, " +
            format_number(a.reference_hypervolume, 6) + ".";
  return note;
}

// The three points' failure rates pooled over every optimizer's runs.
struct PooledTest {
  std::string point;
  std::vector<double> failure, effort;
};
std::vector<PooledTest> pooled_tests(const MultiObjectiveAnalysis& a) {
  std::vector<PooledTest> out;
  for (const char* point : {"best_J", "knee", "best_effort"}) {
    PooledTest t{point, {}, {}};
    for (const MultiObjectiveOptimizerResults& o : a.optimizers)
      for (const RunRecord* r : o.runs)
        if (const FrontPointRecord* p = r->multi_objective->point(point); p && p->held_out) {
          t.failure.push_back(p->held_out->failure_rate);
          t.effort.push_back(p->f[1]);
        }
    if (!t.failure.empty()) out.push_back(std::move(t));
  }
  return out;
}

}  // namespace

Table hypervolume_table(const MultiObjectiveAnalysis& a) {
  Table t{"Final hypervolume over seeds, by median (higher is better); the gap is to " +
              std::string(a.reference_is_campaign_best ? "the campaign's best"
                                                       : "the reference front") +
              "; rank-sum test of each optimizer against the baseline " + a.baseline +
              ", Holm-corrected over the optimizers (won: a larger hypervolume).",
          {"rank", "optimizer", "runs", "median HV", "IQR", "median gap", "median front size",
           "p (Holm)", "vs " + a.baseline},
          {}};
  std::size_t rank = 0;
  for (const MultiObjectiveOptimizerResults& o : a.optimizers) {
    ++rank;
    const bool baseline = o.optimizer == a.baseline;
    t.rows.push_back({std::to_string(rank), o.optimizer, std::to_string(o.runs.size()),
                      format_number(o.median_hypervolume, 4), format_number(o.iqr_hypervolume, 3),
                      format_number(a.reference_hypervolume - o.median_hypervolume, 3),
                      std::to_string(o.median_front_size),
                      baseline || !o.against_baseline ? "" : format_p(o.against_baseline->p_holm),
                      baseline                                       ? "baseline"
                      : !o.against_baseline                          ? ""
                      : o.against_baseline->verdict == Verdict::won  ? "larger"
                      : o.against_baseline->verdict == Verdict::lost ? "smaller"
                                                                     : "not significant"});
  }
  return t;
}

std::string hypervolume_finding(const MultiObjectiveAnalysis& a) {
  const MultiObjectiveOptimizerResults& best = a.optimizers.front();
  std::size_t worse = 0, better = 0;
  for (const MultiObjectiveOptimizerResults& o : a.optimizers)
    if (o.against_baseline) {
      worse += o.against_baseline->verdict == Verdict::lost;
      better += o.against_baseline->verdict == Verdict::won;
    }
  std::string s = best.optimizer + " has the largest median hypervolume on " + a.problem + ", " +
                  format_number(best.median_hypervolume, 3);
  if (a.optimizers.size() == 1) return s + ".";
  // The runner-up, where the tests cannot tell it from the best: no winner is claimed.
  const MultiObjectiveOptimizerResults& next = a.optimizers[1];
  const MultiObjectiveOptimizerResults& tested = best.optimizer == a.baseline ? next : best;
  if (!tested.against_baseline || tested.against_baseline->verdict == Verdict::tie)
    s += ", not significantly above " + next.optimizer + "'s " +
         format_number(next.median_hypervolume, 3);
  s += "; against the baseline " + a.baseline + ", " + std::to_string(worse) + " of " +
       std::to_string(a.optimizers.size() - 1) + " are significantly worse";
  if (better > 0) s += " and " + std::to_string(better) + " significantly better";
  return s + ".";
}

Table front_test_table(const MultiObjectiveAnalysis& a) {
  Table t{
      "The held-out test (32 variants of the distribution flight on step, figure8, helix and "
      "square, 128 flights) of three points of each run's front, medians over the runs: the "
      "point's training J and effort, the failure rate over all test flights, and the "
      "survivors' mean J over the four trajectories (a run with no survivor on some "
      "trajectory has none, and is counted apart).",
      {"optimizer", "point", "training J", "training effort", "runs", "failure rate",
       "survivors' J", "runs without survivors"},
      {}};
  for (const MultiObjectiveOptimizerResults& o : a.optimizers)
    for (const PointTestSummary& p : o.tests)
      t.rows.push_back({o.optimizer, point_label(p.point), format_number(p.median_j, 4),
                        format_number(p.median_effort, 4), std::to_string(p.runs),
                        format_percent(p.median_failure_rate),
                        p.median_survivor_j ? format_number(*p.median_survivor_j, 4) : "none",
                        std::to_string(p.runs_without_survivors)});
  return t;
}

std::string front_test_finding(const MultiObjectiveAnalysis& a) {
  const std::vector<PooledTest> pooled = pooled_tests(a);
  if (pooled.empty()) return "No run of " + a.problem + " holds a held-out test of its front.";
  std::string s = "Over every run, the median failure rate on the test set is";
  for (std::size_t i = 0; i < pooled.size(); ++i)
    s += std::string(i == 0 ? " " : (i + 1 == pooled.size() ? " and " : ", ")) +
         format_percent(median(pooled[i].failure)) + " at the " + point_label(pooled[i].point) +
         " points (median effort " + format_number(median(pooled[i].effort), 3) + ")";
  const auto find = [&](const char* name) -> const PooledTest* {
    for (const PooledTest& p : pooled)
      if (p.point == name) return &p;
    return nullptr;
  };
  const PooledTest* best_j = find("best_J");
  const PooledTest* best_effort = find("best_effort");
  if (best_j && best_effort) {
    // A claim only where the rank-sum test over the runs makes it.
    const Comparison c =
        rank_sum_comparisons({{"best_effort", "best_J", best_effort->failure, best_j->failure}})
            .front();
    s += c.verdict == Verdict::won
             ? ": lower effort buys survival (rank-sum " + p_in_words(c.p_value) + ")"
         : c.verdict == Verdict::lost
             ? ": the lowest-effort points fail more (rank-sum " + p_in_words(c.p_value) + ")"
             : ": the test cannot tell the lowest-effort points' "
               "failures from the best-J points' (rank-sum " +
                   p_in_words(c.p_value) + ")";
  }
  return s + ".";
}

std::vector<Section> multi_objective_sections(const MultiObjectiveAnalysis& a,
                                              const std::map<std::string, std::string>& colours,
                                              const RenderFigure& render) {
  const std::string p = slug(a.problem);
  std::vector<Section> out;
  const MultiObjectiveOptimizerResults& best = a.optimizers.front();
  std::string summary = best.optimizer + "'s median front covers " +
                        format_percent(best.median_hypervolume) + " of " + a.problem + "'s frame";
  if (!a.reference_is_campaign_best)
    summary += ", against the reference front's " + format_percent(a.reference_hypervolume);
  Section overview{2, summary + ".", "multi-objective problem " + a.problem, {}, {}, {}};
  overview.notes.push_back(frame_note(a));
  for (const std::string& note : a.notes) overview.notes.push_back(note);
  out.push_back(std::move(overview));

  Section ranking{3, hypervolume_finding(a), a.problem + ": hypervolume", {}, {}, {}};
  ranking.tables.push_back(hypervolume_table(a));
  out.push_back(std::move(ranking));

  // Attainment surfaces, in the frame's box (the region the hypervolume measures).
  std::vector<AttainmentSeries> series;
  double x_min = std::numeric_limits<double>::infinity(), y_min = x_min;
  double x_max = 0.0, y_max = 0.0;
  for (const MultiObjectiveOptimizerResults& o : a.optimizers) {
    series.push_back(
        {o.optimizer, colours.at(o.optimizer), o.best_surface, o.median_surface, o.worst_surface});
    for (const auto& q : o.best_surface) {
      x_min = std::min(x_min, q[0]);
      y_min = std::min(y_min, q[1]);
      x_max = std::max(x_max, q[0]);
      y_max = std::max(y_max, q[1]);
    }
  }
  if (a.frame) {  // the box the hypervolume measures
    x_min = a.frame->ideal[0];
    y_min = a.frame->ideal[1];
    x_max = a.frame->nadir[0];
    y_max = a.frame->nadir[1];
  }
  if (!std::isfinite(x_min) || !(x_min < x_max)) x_min = x_max > 0 ? x_max / 10 : 0.0;
  if (!std::isfinite(y_min) || !(y_min < y_max)) y_min = 0.0;
  const bool log_x = x_min > 0 && x_max / x_min > 20;
  std::string attainment_finding = "No run has a point in the frame's box.";
  const MultiObjectiveOptimizerResults* lowest_first = nullptr;
  const MultiObjectiveOptimizerResults* lowest_second = nullptr;
  for (const MultiObjectiveOptimizerResults& o : a.optimizers) {
    if (o.median_surface.empty()) continue;
    if (!lowest_first || o.median_surface.front()[0] < lowest_first->median_surface.front()[0])
      lowest_first = &o;
    if (!lowest_second || o.median_surface.back()[1] < lowest_second->median_surface.back()[1])
      lowest_second = &o;
  }
  if (lowest_first && lowest_second)
    attainment_finding =
        "At the median, " + lowest_first->optimizer + " reaches the lowest " + a.objectives[0] +
        ", " + format_number(lowest_first->median_surface.front()[0], 4) + " (at " +
        a.objectives[1] + " " + format_number(lowest_first->median_surface.front()[1], 3) +
        "), and " + lowest_second->optimizer + " the lowest " + a.objectives[1] + ", " +
        format_number(lowest_second->median_surface.back()[1], 4) + " (at " + a.objectives[0] +
        " " + format_number(lowest_second->median_surface.back()[0], 3) + ").";
  Section attainment{3, attainment_finding, a.problem + ": attainment surfaces", {}, {}, {}};
  attainment.notes.push_back(
      "The empirical attainment function (Fonseca & Fleming 1996; Lopez-Ibanez, Paquete & "
      "Stutzle 2010): the k% attainment surface bounds the objective vectors that at least k% of "
      "an optimizer's runs reached (weakly dominated by their final fronts). The line is the "
      "median "
      "(50%) surface, the shading lies between the 25% and the 75% surfaces. Drawn in the frame's "
      "box, where the hypervolume is measured.");
  attainment.figures.push_back(
      render(attainment_figure({a.problem + ": median attainment surfaces with 25-75% bands",
                                a.objectives[0] + (log_x ? " (log)" : ""), a.objectives[1]},
                               series, x_min, x_max, y_min, y_max, log_x),
             p + "-attainment",
             "Median attainment surface per optimizer (line) and the band between its 25% and 75% "
             "attainment surfaces (shaded), in (" +
                 a.objectives[0] + ", " + a.objectives[1] + ")."));
  out.push_back(std::move(attainment));

  const std::vector<double> targets = hypervolume_gap_targets();
  std::vector<EcdfSeries> ecdfs;
  const MultiObjectiveOptimizerResults* most = nullptr;
  for (const MultiObjectiveOptimizerResults& o : a.optimizers) {
    ecdfs.push_back({o.optimizer, colours.at(o.optimizer), o.gap_ecdf});
    const double last = o.gap_ecdf.empty() ? 0.0 : o.gap_ecdf.back().fraction;
    const double best = !most || most->gap_ecdf.empty() ? 0.0 : most->gap_ecdf.back().fraction;
    if (!most || last > best) most = &o;
  }
  const double solved = most->gap_ecdf.empty() ? 0.0 : most->gap_ecdf.back().fraction;
  Section gaps{3,
               most->optimizer + " reaches the most hypervolume-gap targets on " + a.problem +
                   ", " + format_percent(solved) + " of its (run, target) pairs by the end",
               a.problem + ": hypervolume gap",
               {},
               {},
               {}};
  gaps.notes.push_back(
      "bbob-biobj's view (cocopp): each run's hypervolume gap, the reference hypervolume minus its "
      "own after t evaluations, against " +
      std::to_string(targets.size()) +
      " targets from 10^0 down to 10^-3 (5 a decade); the ECDF is the fraction of (run, target) "
      "pairs whose gap is at or below the target by t.");
  gaps.figures.push_back(
      render(ecdf_figure({a.problem + ": runtime ECDF of the hypervolume gap", "evaluations (log)",
                          "fraction of (run, target) pairs reached"},
                         ecdfs, 1.0, std::max(2.0, a.max_evaluations)),
             p + "-hypervolume-gap-ecdf",
             "Runtime ECDF of the hypervolume gap over evaluations, aggregated over the targets."));
  out.push_back(std::move(gaps));

  if (pooled_tests(a).empty()) return out;  // not a quadrotor problem: no test set
  Section test{3, front_test_finding(a), a.problem + ": the front on the test set", {}, {}, {}};
  test.notes.push_back(
      "Three points of each run's final front (chosen among the points inside the frame's box): "
      "the best J, the best effort, and the knee, the point farthest from the line between those "
      "two in normalised objectives, towards the ideal point.");
  test.tables.push_back(front_test_table(a));
  out.push_back(std::move(test));
  return out;
}

}  // namespace quadtune::reports
