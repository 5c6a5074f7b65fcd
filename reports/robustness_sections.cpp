#include "reports/robustness_sections.h"

#include <algorithm>
#include <functional>

#include "reports/format.h"
#include "reports/tables.h"

namespace quadtune::reports {
namespace {

std::string j_cell(const std::optional<double>& j) {
  return j ? format_j(*j) : "no survivor";
}

std::string optional_number_cell(const std::optional<double>& value) {
  return value ? format_number(*value, 4) : "no survivor";
}

std::string optional_percent_cell(const std::optional<double>& value) {
  return value ? format_percent(*value) : "no survivor";
}

std::string count_cell(unsigned long long failures, unsigned long long flights) {
  return std::to_string(failures) + "/" + std::to_string(flights);
}

// p, p (Holm) and the verdict of a test, or why there is none.
std::vector<std::string> test_cells(const OptimizerRobustness& o,
                                    const std::optional<Comparison>& test, bool has_reference) {
  if (test) return {format_p(test->p_value), format_p(test->p_holm), verdict_name(test->verdict)};
  const std::string why = o.optimizer == kReferenceOptimizer ? "reference"
                          : has_reference                    ? "-"
                                                             : "no fpa";
  return {why, why, why};
}

// The median failure rate and survivors' mean J as a sentence's parenthesis.
std::string keys(const OptimizerRobustness& o) {
  return "median failure rate " + format_percent(o.median_failure_rate) +
         ", median survivors' mean J " +
         (o.median_mean_j ? format_j(*o.median_mean_j) : "undefined (no survivor on a trajectory)");
}

std::size_t rank_of(const ProblemRobustness& r, const std::string& optimizer) {
  for (std::size_t i = 0; i < r.ranked.size(); ++i)
    if (r.ranked[i].optimizer == optimizer) return i + 1;
  return 0;
}

bool same_keys(const OptimizerRobustness& a, const OptimizerRobustness& b) {
  return !ranks_before(a, b) && !ranks_before(b, a);
}

std::string list_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

// A column per (quantity, trajectory), the quantities' columns grouped: a row per optimizer.
struct TrajectoryColumn {
  std::string quantity;
  std::function<std::string(const TrajectoryRobustness&)> cell;
};
Table per_trajectory_table(const ProblemRobustness& r, const std::string& caption,
                           const std::vector<TrajectoryColumn>& columns) {
  Table t;
  t.caption = caption;
  t.header = {"optimizer"};
  for (const TrajectoryColumn& c : columns)
    for (const std::string& trajectory : r.trajectories)
      t.header.push_back(trajectory + ": " + c.quantity);
  for (const OptimizerRobustness& o : r.ranked) {
    std::vector<std::string> row = {o.optimizer};
    for (const TrajectoryColumn& c : columns)
      for (const TrajectoryRobustness& x : o.trajectories) row.push_back(c.cell(x));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace

Table robustness_ranking_table(const ProblemRobustness& r) {
  Table t;
  t.caption =
      "Ranked on the test set (MODEL.md section 10): the median over seeds of the failure rate "
      "over all test flights first, then the median of the survivors' mean J over the "
      "trajectories (a seed with no survivor on some trajectory has none, and ranks after every "
      "number). Each criterion has its own two-sided rank-sum test against " +
      std::string(kReferenceOptimizer) + ", Holm-corrected over the optimizers; won/lost at " +
      format_number(kSignificance) + " after correction, otherwise tie.";
  const std::string vs = std::string("vs ") + kReferenceOptimizer;
  t.header = {"rank",
              "optimizer",
              "seeds",
              "median failure rate",
              "failures (all seeds)",
              "failure rate: p",
              "failure rate: p (Holm)",
              "failure rate: " + vs,
              "median survivors' mean J",
              "mean J: p",
              "mean J: p (Holm)",
              "mean J: " + vs};
  for (std::size_t i = 0; i < r.ranked.size(); ++i) {
    const OptimizerRobustness& o = r.ranked[i];
    std::vector<std::string> row = {
        std::to_string(i + 1), o.optimizer, std::to_string(o.seeds.size()),
        format_percent(o.median_failure_rate), count_cell(o.failures, o.flights)};
    for (const std::string& c : test_cells(o, o.failure_test, r.has_reference)) row.push_back(c);
    row.push_back(j_cell(o.median_mean_j));
    for (const std::string& c : test_cells(o, o.mean_j_test, r.has_reference)) row.push_back(c);
    t.rows.push_back(std::move(row));
  }
  return t;
}

Table failure_table(const ProblemRobustness& r) {
  return per_trajectory_table(
      r,
      "Failure rate per test trajectory: the median over seeds of the share of the variants "
      "that diverged, then the failures over all seeds; and the median of the survivors' CVaR "
      "(the mean of the worst ceil(0.2 n) of the n survivors' J).",
      {{"failure rate",
        [](const TrajectoryRobustness& x) {
          return format_percent(x.median_failure_rate) + " (" + count_cell(x.failures, x.flights) +
                 ")";
        }},
       {"CVaR J", [](const TrajectoryRobustness& x) { return j_cell(x.median_cvar_j); }}});
}

Table effort_table(const ProblemRobustness& r) {
  return per_trajectory_table(
      r,
      "Effort (RMS of (W_i - W_h) / W_h) and saturation (the share of samples with a commanded "
      "W_i^2 outside [0, W_max^2]), MODEL.md section 9.6: each the survivors' mean, median over "
      "the seeds that have survivors on the trajectory.",
      {{"effort",
        [](const TrajectoryRobustness& x) { return optional_number_cell(x.median_effort); }},
       {"saturation",
        [](const TrajectoryRobustness& x) { return optional_percent_cell(x.median_saturation); }}});
}

Table training_table(const TrainingComparison& c) {
  const std::string n = c.nominal->problem, r = c.robust->problem;
  Table t;
  t.caption = "Each optimizer trained on " + n + " and trained on " + r +
              ", both judged on the same test set (medians over seeds, ranks within each "
              "problem's robustness ranking). The last two columns: the rank-sum test of the " +
              r + "-trained failure rates against the " + n +
              "-trained ones, Holm-corrected over the optimizers.";
  t.header = {"optimizer",
              n + "-trained: seeds",
              n + "-trained: failure rate",
              n + "-trained: mean J",
              n + "-trained: rank",
              r + "-trained: seeds",
              r + "-trained: failure rate",
              r + "-trained: mean J",
              r + "-trained: rank",
              "failure rate: p (Holm)",
              "robust training"};
  const auto side = [](const ProblemRobustness& p, const OptimizerRobustness* o) {
    if (!o) return std::vector<std::string>{"0", "did not run", "did not run", "-"};
    return std::vector<std::string>{
        std::to_string(o->seeds.size()), format_percent(o->median_failure_rate),
        j_cell(o->median_mean_j), std::to_string(rank_of(p, o->optimizer))};
  };
  for (const TrainingRow& row : c.rows) {
    std::vector<std::string> cells = {row.optimizer};
    for (const std::string& s : side(*c.nominal, row.nominal)) cells.push_back(s);
    for (const std::string& s : side(*c.robust, row.robust)) cells.push_back(s);
    if (row.failure_test) {
      cells.push_back(format_p(row.failure_test->p_holm));
      cells.push_back(row.failure_test->verdict == Verdict::won    ? "fails less"
                      : row.failure_test->verdict == Verdict::lost ? "fails more"
                                                                   : "no significant change");
    } else {
      cells.insert(cells.end(), {"-", "-"});
    }
    t.rows.push_back(std::move(cells));
  }
  return t;
}

std::string robustness_finding(const ProblemRobustness& r) {
  const OptimizerRobustness& leader = r.ranked.front();
  std::string s =
      leader.optimizer + " ranks first on " + r.problem + "'s test set (" + keys(leader) + ")";
  std::vector<std::string> tied;
  for (std::size_t i = 1; i < r.ranked.size(); ++i)
    if (same_keys(leader, r.ranked[i])) tied.push_back(r.ranked[i].optimizer);
  if (!tied.empty()) s += ", tied on both with " + list_names(tied);
  const OptimizerRobustness* reference = r.find(kReferenceOptimizer);
  if (reference && reference != &leader) {
    s += ", against " + keys(*reference) + " for " + kReferenceOptimizer;
    if (leader.failure_test)
      s += leader.failure_test->verdict == Verdict::tie
               ? " (failure rates not significantly different after Holm)"
               : " (failure rate " + verdict_name(leader.failure_test->verdict) + " at p (Holm) " +
                     format_p(leader.failure_test->p_holm) + ")";
  }
  return s + ".";
}

std::string failure_finding(const ProblemRobustness& r) {
  unsigned long long all_failures = 0, all_flights = 0;
  std::string worst;
  unsigned long long worst_failures = 0, worst_flights = 0;
  for (const std::string& trajectory : r.trajectories) {
    unsigned long long failures = 0, flights = 0;
    for (const OptimizerRobustness& o : r.ranked)
      for (const TrajectoryRobustness& x : o.trajectories)
        if (x.trajectory == trajectory) {
          failures += x.failures;
          flights += x.flights;
        }
    all_failures += failures;
    all_flights += flights;
    if (failures > worst_failures) {
      worst = trajectory;
      worst_failures = failures;
      worst_flights = flights;
    }
  }
  if (all_failures == 0)
    return "No optimizer's gains fail on any of the " + std::to_string(all_flights) +
           " test flights of " + r.problem + " (all optimizers and seeds).";
  std::vector<std::string> never;
  for (const OptimizerRobustness& o : r.ranked)
    if (o.failures == 0) never.push_back(o.optimizer);
  std::string s = worst + " has the most test-set failures on " + r.problem + ", " +
                  count_cell(worst_failures, worst_flights) +
                  " flights over all optimizers and seeds (" +
                  count_cell(all_failures, all_flights) + " on all trajectories)";
  s += never.empty()
           ? "; every optimizer fails at least once"
           : "; " + list_names(never) + (never.size() == 1 ? " never fails" : " never fail");
  return s + ".";
}

std::string effort_finding(const ProblemRobustness& r) {
  const OptimizerRobustness* most = nullptr;
  const TrajectoryRobustness* most_at = nullptr;
  for (const OptimizerRobustness& o : r.ranked)
    for (const TrajectoryRobustness& x : o.trajectories)
      if (x.median_saturation && (!most_at || *x.median_saturation > *most_at->median_saturation)) {
        most = &o;
        most_at = &x;
      }
  if (!most) return "No survivor on " + r.problem + "'s test set to measure effort and saturation.";
  std::string s = most->optimizer + " saturates the most on " + r.problem + "'s test set, on " +
                  most_at->trajectory + " in a median " +
                  format_percent(*most_at->median_saturation) + " of the samples";
  // The lowest effort on the same trajectory, for scale.
  const OptimizerRobustness* calm = nullptr;
  std::optional<double> calm_effort;
  for (const OptimizerRobustness& o : r.ranked)
    for (const TrajectoryRobustness& x : o.trajectories)
      if (x.trajectory == most_at->trajectory && x.median_effort &&
          (!calm_effort || *x.median_effort < *calm_effort)) {
        calm = &o;
        calm_effort = x.median_effort;
      }
  if (calm)
    s += "; " + calm->optimizer + " has the lowest median effort there, " +
         format_number(*calm_effort, 4);
  return s + ".";
}

std::string training_finding(const TrainingComparison& c) {
  const OptimizerRobustness& nominal = c.nominal->ranked.front();
  const OptimizerRobustness& robust = c.robust->ranked.front();
  const std::string n = c.nominal->problem, r = c.robust->problem;
  std::string s;
  // Every nominal-trained optimizer with the same keys (say, all failing every test flight): no
  // winner to change, and naming the first in campaign order as one would mislead.
  const bool nominal_all_tied =
      c.nominal->ranked.size() > 1 && same_keys(nominal, c.nominal->ranked.back());
  if (nominal_all_tied && nominal.optimizer != robust.optimizer)
    s = "Robust training finds a winner where nominal training has none: trained on " + n +
        ", every optimizer ties on the test set (" + keys(nominal) + "); trained on " + r + ", " +
        robust.optimizer + " ranks first (" + keys(robust) + ")";
  else if (nominal.optimizer == robust.optimizer)
    s = "Robust training does not change the winner: " + nominal.optimizer +
        " ranks first on the test set both trained on " + n + " (" + keys(nominal) +
        ") and trained on " + r + " (" + keys(robust) + ")";
  else
    s = "Robust training changes the winner: " + nominal.optimizer + " ranks first trained on " +
        n + " (" + keys(nominal) + "), " + robust.optimizer + " trained on " + r + " (" +
        keys(robust) + ")";
  std::size_t both = 0, lower = 0, significant = 0;
  for (const TrainingRow& row : c.rows) {
    if (!row.nominal || !row.robust) continue;
    ++both;
    if (row.robust->median_failure_rate < row.nominal->median_failure_rate) ++lower;
    if (row.failure_test && row.failure_test->verdict == Verdict::won) ++significant;
  }
  if (both > 0)
    s += "; " + r + " training lowers the median failure rate for " + std::to_string(lower) +
         " of " + std::to_string(both) + " optimizers (significantly for " +
         std::to_string(significant) + " after Holm)";
  return s + ".";
}

std::vector<Section> robustness_sections(const ProblemRobustness& r) {
  Section ranking{3, robustness_finding(r), r.problem + ": robustness on the test set", {}, {}, {}};
  ranking.notes.push_back(
      "Each run's best gains flown on the test set, which no optimizer sees in training: " +
      std::to_string(r.variants) + " variants of the distribution " + r.distribution +
      " (MODEL.md section 10: motor lag, control delay, sensor noise, wind and model error), set "
      "seed " +
      std::to_string(r.set_seed) + ", on each of " + list_names(r.trajectories) +
      ". A flight fails when it diverges; J statistics are over the survivors, without the "
      "divergence penalty.");
  if (r.without_held_out > 0)
    ranking.notes.push_back(std::to_string(r.without_held_out) + " record(s) of " + r.problem +
                            " hold no held_out (written by an older quadtune) and are not "
                            "counted here.");
  ranking.tables.push_back(robustness_ranking_table(r));
  Section failures{3,  failure_finding(r), r.problem + ": test-set failures per trajectory",
                   {}, {failure_table(r)}, {}};
  Section effort{3,  effort_finding(r), r.problem + ": test-set effort and saturation",
                 {}, {effort_table(r)}, {}};
  return {std::move(ranking), std::move(failures), std::move(effort)};
}

Section no_held_out_section(const std::string& problem) {
  return {3,
          "No record of " + problem +
              " holds a held-out test (held_out, written since quadtune's robust problems), so "
              "there is no robustness ranking for it",
          problem + ": robustness",
          {},
          {},
          {}};
}

Section training_section(const TrainingComparison& c) {
  Section s{2,
            training_finding(c),
            "nominal against robust training, " + c.nominal->problem + " and " + c.robust->problem,
            {},
            {training_table(c)},
            {}};
  s.notes.push_back(
      "Which optimizer finds gains that fly: " + c.robust->problem +
      " trains on the training set of MODEL.md section 10 (16 variants of the distribution "
      "flight, set seed 1), " +
      c.nominal->problem + " on the idealised flight alone. Both are judged on the same " +
      std::to_string(c.nominal->variants) + " test variants (set seed " +
      std::to_string(c.nominal->set_seed) + ") on " + list_names(c.nominal->trajectories) +
      ", which neither sees.");
  return s;
}

std::vector<BoxSeries> test_j_boxes(const ProblemRobustness& r,
                                    const std::map<std::string, std::string>& colours) {
  std::vector<BoxSeries> boxes;
  for (const OptimizerRobustness& o : r.ranked) {
    BoxSeries b{o.optimizer, colours.at(o.optimizer), {}};
    for (const std::optional<double>& j : o.mean_j)
      if (j) b.values.push_back(*j);
    if (!b.values.empty()) boxes.push_back(std::move(b));
  }
  return boxes;
}

}  // namespace quadtune::reports
