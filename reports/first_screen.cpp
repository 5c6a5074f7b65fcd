#include "quadtune/reports/first_screen.h"

#include <cmath>
#include <limits>

#include "quadtune/reports/findings.h"
#include "quadtune/reports/format.h"
#include "quadtune/reports/robustness_sections.h"

namespace quadtune::reports {
namespace {

struct Answer {
  std::string best, by_how_much, significant;
};

// Who is best on the problem, by how much, and whether significantly: against the baseline, or,
// where the best is the baseline, against the runner-up.
Answer answer_of(const ProblemAnalysis& a) {
  const std::vector<const OptimizerResults*> ranked = a.by_median();
  const OptimizerResults& best = *ranked.front();
  Answer out;
  out.best = best.optimizer + ", median J " + format_j(best.accuracy.median);
  if (ranked.size() == 1) return {out.best, "the only optimizer", "-"};
  if (!a.floor.can_separate()) {
    out.best = "none separable; lowest median " + out.best;
    out.significant = "cannot be: smallest p (Holm) " + format_number(a.floor.smallest_holm, 3) +
                      " with " + seeds_phrase(a);
  }
  const OptimizerResults& other = best.optimizer == a.baseline ? *ranked[1] : *a.find(a.baseline);
  const double ratio = best.accuracy.median > 0 ? other.accuracy.median / best.accuracy.median
                                                : std::numeric_limits<double>::infinity();
  out.by_how_much = other.optimizer +
                    (other.optimizer == a.baseline ? " (baseline) " : " (next) ") +
                    format_j(other.accuracy.median) +
                    (!std::isfinite(ratio) ? ""
                     : ratio > 1000        ? ", over 1000x higher"
                                           : ", " + format_ratio(ratio) + " higher");
  if (!out.significant.empty()) return out;
  const Comparison* c =
      a.comparison_of(best.optimizer == a.baseline ? other.optimizer : best.optimizer);
  out.significant = c ? (c->verdict == Verdict::tie ? "no" : "yes") + std::string(": p (Holm) ") +
                            format_p(c->p_holm)
                      : "-";
  return out;
}

std::string cost_of(const OptimizerResults& o) {
  if (o.cost.per_run_s)
    return format_seconds(*o.cost.per_run_s) + " a run; own CPU " +
           format_seconds(o.cost.overhead_per_evaluation_s.value_or(0.0)) + " per evaluation";
  return "not recorded; wall " + format_seconds(o.cost.median_wall_s) + " a run (context)";
}

std::string test_set_of(const std::string& optimizer, const ProblemRobustness* r) {
  if (!r) return "not tested";
  const OptimizerRobustness* o = r->find(optimizer);
  if (!o) return "not tested";
  const unsigned long long per = o->seeds.empty() ? 0 : o->flights / o->seeds.size();
  return "fails " + rate_with_interval(o->median_failure_rate, o->failure_interval) + " of " +
         std::to_string(per) + " flights (median, " + std::to_string(o->seeds.size()) +
         (o->seeds.size() == 1 ? " seed)" : " seeds)");
}

}  // namespace

Table answers_table(const std::vector<ProblemAnalysis>& problems,
                    const std::map<std::string, ProblemRobustness>& robustness) {
  Table t;
  t.caption =
      "Per problem: the lowest median final J, the baseline's (or the next) above it, "
      "the rank-sum test between them (Holm, at " +
      format_number(kSignificance) +
      "), what a run of the best costs, and how its gains fare on the held-out test set "
      "(95% bootstrap interval over seeds).";
  t.header = {"problem",          "runs", "best", "by how much", "significant?", "cost of the best",
              "held-out test set"};
  for (const ProblemAnalysis& a : problems) {
    const Answer answer = answer_of(a);
    const OptimizerResults& best = *a.by_median().front();
    const auto r = robustness.find(a.problem);
    t.rows.push_back({a.problem, seeds_phrase(a) + ", budget " + format_number(a.max_budget, 6),
                      answer.best, answer.by_how_much, answer.significant, cost_of(best),
                      test_set_of(best.optimizer, r == robustness.end() ? nullptr : &r->second)});
  }
  return t;
}

std::vector<std::string> headlines(const std::vector<ProblemAnalysis>& problems,
                                   const std::optional<CrossProblemRanking>& ranking,
                                   const std::optional<TrainingComparison>& training) {
  std::vector<std::string> out;
  if (training) out.push_back(training_finding(*training));
  for (const ProblemAnalysis& a : problems) {
    std::string finding = statistics_finding(a);
    // "On step, against fpa ...": the finding continues the sentence.
    if (!finding.empty() && finding[0] >= 'A' && finding[0] <= 'Z')
      finding[0] = static_cast<char>(finding[0] - 'A' + 'a');
    out.push_back("On " + a.problem + ", " + finding);
  }
  if (ranking) out.push_back(ranking_finding(problems, ranking));
  return out;
}

}  // namespace quadtune::reports
