#include "quadtune/reports/robustness_sections.h"

#include <algorithm>
#include <functional>

#include "quadtune/reports/findings.h"
#include "quadtune/reports/format.h"
#include "quadtune/reports/tables.h"

namespace quadtune::reports {
namespace {

constexpr const char* kNoSurvivor = "no survivor";

std::string j_cell(const std::optional<double>& j) {
  return j ? format_j(*j) : kNoSurvivor;
}

std::string count_cell(unsigned long long failures, unsigned long long flights) {
  return std::to_string(failures) + "/" + std::to_string(flights);
}

// p (Holm) and the verdict of a test against the baseline in one cell, or why there is none.
std::string test_cell(const OptimizerRobustness& o, const std::optional<Comparison>& test,
                      const std::string& baseline) {
  if (o.optimizer == baseline) return "baseline";
  if (!test) return "-";
  return format_p(test->p_holm) + ", " + verdict_name(test->verdict);
}

bool same_keys(const OptimizerRobustness& a, const OptimizerRobustness& b) {
  return !ranks_before(a, b) && !ranks_before(b, a);
}

std::string seeds_of(const ProblemRobustness& r) {
  std::size_t least = r.ranked.front().seeds.size(), most = least;
  for (const OptimizerRobustness& o : r.ranked) {
    least = std::min(least, o.seeds.size());
    most = std::max(most, o.seeds.size());
  }
  return (least == most ? "" : std::to_string(least) + " to ") + std::to_string(most) +
         (most == 1 ? " seed" : " seeds");
}

std::string flights_of(const ProblemRobustness& r) {
  const OptimizerRobustness& o = r.ranked.front();
  const unsigned long long per_record = o.seeds.empty() ? 0 : o.flights / o.seeds.size();
  return std::to_string(per_record) + " test flights";
}

// A column per trajectory, a row per optimizer in rank order.
Table per_trajectory_table(const ProblemRobustness& r, const std::string& caption,
                           const std::function<std::string(const TrajectoryRobustness&)>& cell) {
  Table t;
  t.caption = caption;
  t.header = {"optimizer"};
  for (const std::string& trajectory : r.trajectories) t.header.push_back(trajectory);
  for (const OptimizerRobustness& o : r.ranked) {
    std::vector<std::string> row = {o.optimizer};
    for (const TrajectoryRobustness& x : o.trajectories) row.push_back(cell(x));
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string problem_names(const TrainingComparison& c) {
  std::vector<std::string> names;
  for (const TrainingProblem& t : c.problems) names.push_back(t.robustness->problem);
  return list_names(names);
}

}  // namespace

std::string rate_with_interval(double rate, const Interval& i) {
  return format_percent(rate) + " [" + format_percent(i.low) + ", " + format_percent(i.high) + "]";
}

Table robustness_ranking_table(const ProblemRobustness& r) {
  Table t;
  t.caption =
      "Ranked on the test set (docs/model.md section 10): the median over seeds of the failure "
      "rate "
      "over all test flights (with a 95% bootstrap interval over the seeds) first, then the "
      "median of the survivors' mean J over the trajectories (a seed with no survivor on some "
      "trajectory has none, and ranks after every number). Each criterion has its own two-sided "
      "rank-sum test against " +
      r.baseline + ", Holm-corrected over the optimizers: p (Holm), then lower or higher at " +
      format_number(kSignificance) + ", otherwise not significant.";
  const std::string vs = "against " + r.baseline;
  t.header = {"rank",
              "optimizer",
              "seeds",
              "median failure rate [95%]",
              "failures (all seeds)",
              "failure rate " + vs,
              "median survivors' mean J",
              "mean J " + vs};
  for (std::size_t i = 0; i < r.ranked.size(); ++i) {
    const OptimizerRobustness& o = r.ranked[i];
    t.rows.push_back({std::to_string(i + 1), o.optimizer, std::to_string(o.seeds.size()),
                      rate_with_interval(o.median_failure_rate, o.failure_interval),
                      count_cell(o.failures, o.flights), test_cell(o, o.failure_test, r.baseline),
                      j_cell(o.median_mean_j), test_cell(o, o.mean_j_test, r.baseline)});
  }
  return t;
}

Table failure_table(const ProblemRobustness& r) {
  Table t = per_trajectory_table(
      r,
      "Failure rate per test trajectory: the median over seeds of the share of the variants "
      "that diverged, the failures over all seeds, and where any survived the median of the "
      "survivors' CVaR (the mean of the worst ceil(0.2 n) of the n survivors' J).",
      [](const TrajectoryRobustness& x) {
        return format_percent(x.median_failure_rate) + " (" + count_cell(x.failures, x.flights) +
               ")" + (x.median_cvar_j ? ", CVaR " + format_j(*x.median_cvar_j) : "");
      });
  return t;
}

Table effort_table(const ProblemRobustness& r) {
  Table t = per_trajectory_table(
      r,
      "Effort (RMS of (W_i - W_h) / W_h) and saturation (the share of samples with a commanded "
      "W_i^2 outside [0, W_max^2]), docs/model.md section 9.6: each the survivors' mean, median "
      "over "
      "the seeds that have survivors on the trajectory.",
      [](const TrajectoryRobustness& x) -> std::string {
        if (!x.median_effort) return kNoSurvivor;
        return "effort " + format_number(*x.median_effort, 3) + ", saturation " +
               format_percent(x.median_saturation.value_or(0.0));
      });
  drop_empty_rows(t, {kNoSurvivor});
  drop_empty_columns(t, {kNoSurvivor});
  return t;
}

Table training_table(const TrainingComparison& c) {
  Table t;
  t.caption =
      "Every optimizer's gains, all seeds, from each training problem, on the same test set: per "
      "trajectory and over all test flights, the mean over the records of the failure rate with a "
      "95% bootstrap interval over the records, and the median of the survivors' mean J (no "
      "survivor ranks after every number); then the rank-sum test of the records' failure rates "
      "against each other training problem, Holm-corrected over the pairs: p (Holm), and whether "
      "this row's gains fail less or more.";
  t.header = {"trained on", "records"};
  for (const PooledTrajectory& x : c.problems.front().trajectories)
    t.header.push_back(x.trajectory);
  t.header.push_back("all test flights");
  for (const TrainingProblem& other : c.problems)
    t.header.push_back("against " + other.robustness->problem);
  for (const TrainingProblem& p : c.problems) {
    std::vector<std::string> row = {p.robustness->problem, std::to_string(p.failure_rates.size())};
    for (const PooledTrajectory& column : c.problems.front().trajectories) {
      const auto x = std::find_if(
          p.trajectories.begin(), p.trajectories.end(),
          [&](const PooledTrajectory& y) { return y.trajectory == column.trajectory; });
      row.push_back(x == p.trajectories.end()
                        ? "-"
                        : rate_with_interval(x->mean_failure_rate, x->failure_interval) + ", J " +
                              j_cell(x->median_mean_j));
    }
    row.push_back(rate_with_interval(p.mean_failure_rate, p.failure_interval) + ", J " +
                  j_cell(p.median_mean_j));
    for (const TrainingProblem& other : c.problems) {
      const std::string& a = p.robustness->problem;
      const std::string& b = other.robustness->problem;
      std::string cell = "-";
      for (const Comparison& test : c.pooled_tests) {
        // Each pair is tested once; read from this row's side.
        const bool forward = test.optimizer == a && test.against == b;
        const bool backward = test.optimizer == b && test.against == a;
        if (!forward && !backward) continue;
        const Verdict v = forward                         ? test.verdict
                          : test.verdict == Verdict::won  ? Verdict::lost
                          : test.verdict == Verdict::lost ? Verdict::won
                                                          : Verdict::tie;
        cell = format_p(test.p_holm) + (v == Verdict::won    ? ", fails less"
                                        : v == Verdict::lost ? ", fails more"
                                                             : ", not significant");
      }
      row.push_back(cell);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

Table training_optimizer_table(const TrainingComparison& c) {
  Table t;
  t.caption =
      "Per optimizer: the median over its seeds of the failure rate over all test flights and of "
      "the survivors' mean J, for each training problem; then the rank-sum test of its failure "
      "rates between each pair of training problems, Holm-corrected over every optimizer's pairs "
      "together: p (Holm), and whether the first problem's gains fail less or more.";
  t.header = {"optimizer"};
  for (const TrainingProblem& p : c.problems)
    t.header.push_back(p.robustness->problem + "-trained");
  for (std::size_t i = 0; i < c.problems.size(); ++i)
    for (std::size_t j = i + 1; j < c.problems.size(); ++j)
      t.header.push_back(c.problems[j].robustness->problem + " against " +
                         c.problems[i].robustness->problem);
  for (const TrainingRow& row : c.rows) {
    std::vector<std::string> cells = {row.optimizer};
    for (const OptimizerRobustness* o : row.by_problem)
      cells.push_back(o ? format_percent(o->median_failure_rate) + ", J " +
                              j_cell(o->median_mean_j) + " (" + std::to_string(o->seeds.size()) +
                              ")"
                        : "did not run");
    for (std::size_t i = 0; i < c.problems.size(); ++i)
      for (std::size_t j = i + 1; j < c.problems.size(); ++j) {
        const std::string& first = c.problems[j].robustness->problem;
        const std::string& second = c.problems[i].robustness->problem;
        const auto test = std::find_if(row.tests.begin(), row.tests.end(), [&](const auto& x) {
          return x.optimizer == first && x.against == second;
        });
        cells.push_back(test == row.tests.end()         ? "-"
                        : test->verdict == Verdict::won ? format_p(test->p_holm) + ", fails less"
                        : test->verdict == Verdict::lost
                            ? format_p(test->p_holm) + ", fails more"
                            : format_p(test->p_holm) + ", not significant");
      }
    t.rows.push_back(std::move(cells));
  }
  return t;
}

std::string robustness_finding(const ProblemRobustness& r) {
  const OptimizerRobustness& leader = r.ranked.front();
  const std::string where = " of " + r.problem + "'s " + flights_of(r) + " (" + seeds_of(r) + ")";
  if (r.ranked.size() > 1 && !r.floor.can_separate())
    return "Median failure rates run from " + format_percent(leader.median_failure_rate) + " (" +
           leader.optimizer + ") to " + format_percent(r.ranked.back().median_failure_rate) +
           where + "; so few seeds cannot separate them.";
  std::string s = leader.optimizer + " fails least, a median " +
                  rate_with_interval(leader.median_failure_rate, leader.failure_interval) + where;
  std::vector<std::string> tied;
  for (std::size_t i = 1; i < r.ranked.size(); ++i)
    if (same_keys(leader, r.ranked[i])) tied.push_back(r.ranked[i].optimizer);
  if (!tied.empty())
    s += ", tied with " +
         (tied.size() > 3 ? std::to_string(tied.size()) + " others" : list_names(tied));
  if (leader.failure_test)
    s += "; against " + r.baseline + ", p (Holm) " + format_p(leader.failure_test->p_holm) +
         (leader.failure_test->verdict == Verdict::tie ? ", not significant" : ", significant");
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
  return worst + " has the most test-set failures of " + r.problem + "'s gains, " +
         count_cell(worst_failures, worst_flights) + " flights (all optimizers and seeds; " +
         count_cell(all_failures, all_flights) + " on all trajectories).";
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
  return most->optimizer + "'s gains saturate the most on " + r.problem + "'s test set, on " +
         most_at->trajectory + " in a median " + format_percent(*most_at->median_saturation) +
         " of the samples.";
}

std::string training_finding(const TrainingComparison& c) {
  std::vector<const TrainingProblem*> order;
  for (const TrainingProblem& p : c.problems) order.push_back(&p);
  std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) {
    return a->mean_failure_rate < b->mean_failure_rate;
  });
  std::vector<std::string> parts;
  for (const TrainingProblem* p : order)
    parts.push_back(rate_with_interval(p->mean_failure_rate, p->failure_interval) + " trained on " +
                    p->robustness->problem);
  std::size_t significant_pairs = 0;
  for (const Comparison& t : c.pooled_tests) significant_pairs += t.verdict != Verdict::tie;
  const std::string what =
      "The test set's failure rate, over every optimizer and seed: " + list_names(parts);
  if (!c.pooled_floor.can_separate()) return what + "; too few records to separate them.";
  const std::size_t pairs = c.pooled_tests.size();
  return what + "; " +
         (significant_pairs == pairs
              ? (pairs == 1 ? std::string("significant") : "every pair significant")
              : std::to_string(significant_pairs) + " of " + std::to_string(pairs) +
                    (pairs == 1 ? " pair" : " pairs") + " significant") +
         " (rank-sum over records, Holm).";
}

std::vector<Section> robustness_sections(const ProblemRobustness& r) {
  Section ranking{3, robustness_finding(r), r.problem + ": robustness on the test set", {}, {}, {}};
  ranking.notes.push_back(
      "Each run's best gains flown on the test set, which no optimizer sees in training: " +
      std::to_string(r.variants) + " variants of the distribution " + r.distribution +
      " (docs/model.md section 10: motor lag, control delay, sensor noise, wind and model error), "
      "set "
      "seed " +
      std::to_string(r.set_seed) + ", on each of " + list_names(r.trajectories) +
      ". A flight fails when it diverges; J statistics are over the survivors, without the "
      "divergence penalty. The tests are against " +
      r.baseline + ".");
  if (const std::string floor = r.floor.sentence("the optimizers' failure rates"); !floor.empty())
    ranking.notes.push_back(floor);
  if (r.without_held_out > 0)
    ranking.notes.push_back(std::to_string(r.without_held_out) + " record(s) of " + r.problem +
                            " hold no held_out (written by an older quadtune) and are not "
                            "counted here.");
  ranking.tables.push_back(robustness_ranking_table(r));
  Section failures{3,  failure_finding(r), r.problem + ": test-set failures per trajectory",
                   {}, {failure_table(r)}, {}};
  Section effort{3, effort_finding(r), r.problem + ": test-set effort and saturation", {}, {}, {}};
  // A table only where some optimizer has a survivor to measure; else its caption says why not.
  if (Table t = effort_table(r); !t.rows.empty())
    effort.tables.push_back(std::move(t));
  else
    effort.notes.push_back(t.caption);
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
  const TrainingProblem& first = c.problems.front();
  Section s{2,
            training_finding(c),
            "training problems on the same test set: " + problem_names(c),
            {},
            {training_table(c), training_optimizer_table(c)},
            {}};
  s.notes.push_back(
      "Which training finds gains that fly: the robust problems train on the training set of "
      "docs/model.md section 10 (16 variants of the distribution flight, set seed 1) on their "
      "scenarios, step on the idealised flight alone. All are judged on the same " +
      std::to_string(first.robustness->variants) + " test variants (set seed " +
      std::to_string(first.robustness->set_seed) + ") on " +
      list_names(first.robustness->trajectories) + ", which none sees.");
  if (const std::string floor = c.pooled_floor.sentence("the training problems"); !floor.empty())
    s.notes.push_back(floor);
  if (const std::string floor = c.row_floor.sentence("one optimizer's training problems");
      !floor.empty())
    s.notes.push_back(floor);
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
