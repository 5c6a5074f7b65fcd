#include "quadtune/reports/findings.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "quadtune/reports/format.h"
#include "quadtune/reports/tables.h"

namespace quadtune::reports {
namespace {

// The optimizers that reached target k, lowest ERT first.
std::vector<const OptimizerResults*> by_ert(const ProblemAnalysis& a, int k) {
  std::vector<const OptimizerResults*> out;
  for (const OptimizerResults& o : a.optimizers)
    if (o.targets[static_cast<std::size_t>(k)].successes > 0) out.push_back(&o);
  std::stable_sort(out.begin(), out.end(), [k](const auto* x, const auto* y) {
    return x->targets[static_cast<std::size_t>(k)].ert <
           y->targets[static_cast<std::size_t>(k)].ert;
  });
  return out;
}

std::string ert_comparison(const ProblemAnalysis& problem, const OptimizerResults& faster,
                           const OptimizerResults& slower, int k) {
  const double a = faster.targets[static_cast<std::size_t>(k)].ert;
  const double b = slower.targets[static_cast<std::size_t>(k)].ert;
  return faster.optimizer + " reaches " + problem.target_names[static_cast<std::size_t>(k)] +
         " in " + format_ratio(b / a) + " fewer evaluations than " + slower.optimizer + " (ERT " +
         format_number(a, 4) + " against " + format_number(b, 4) + ")";
}

// "pso and ga", or "4 optimizers" when the list is long.
std::string few_names(const std::vector<std::string>& names) {
  if (names.size() > 3) return std::to_string(names.size()) + " optimizers";
  return list_names(names);
}

}  // namespace

std::string list_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

std::string seeds_phrase(const ProblemAnalysis& a) {
  std::size_t least = a.seeds;
  for (const OptimizerResults& o : a.optimizers) least = std::min(least, o.accuracy.runs);
  const std::string most = std::to_string(a.seeds) + (a.seeds == 1 ? " seed" : " seeds");
  return least == a.seeds ? most : std::to_string(least) + " to " + most;
}

std::string accuracy_finding(const ProblemAnalysis& a) {
  const std::vector<const OptimizerResults*> ranked = a.by_median();
  const OptimizerResults& best = *ranked.front();
  const std::string over = " over " + seeds_phrase(a);
  if (ranked.size() == 1)
    return best.optimizer + " has a median final J of " + format_j(best.accuracy.median) + over +
           ".";
  if (!a.floor.can_separate())
    return "Median final J" + over + " runs from " + format_j(best.accuracy.median) + " (" +
           best.optimizer + ") to " + format_j(ranked.back()->accuracy.median) + " (" +
           ranked.back()->optimizer + "); so few seeds cannot separate them.";
  const OptimizerResults* baseline = a.find(a.baseline);
  const OptimizerResults& other = baseline && baseline != &best ? *baseline : *ranked[1];
  return best.optimizer + " has the lowest median final J, " + format_j(best.accuracy.median) +
         over + ", against " + format_j(other.accuracy.median) + " for " + other.optimizer +
         (other.optimizer == a.baseline ? " (the baseline)." : ".");
}

std::string target_finding(const ProblemAnalysis& a) {
  // The tightest target at which the baseline and another optimizer both succeed, else the
  // tightest that two optimizers reach, else the tightest that any reaches.
  for (int k = kTargetCount - 1; k >= 0; --k) {
    const auto reached = by_ert(a, k);
    const auto baseline = std::find_if(reached.begin(), reached.end(),
                                       [&](const auto* o) { return o->optimizer == a.baseline; });
    if (baseline == reached.end() || reached.size() < 2) continue;
    if (reached.front() != *baseline)
      return ert_comparison(a, *reached.front(), **baseline, k) + ".";
    return ert_comparison(a, **baseline, *reached[1], k) + ".";
  }
  for (int k = kTargetCount - 1; k >= 0; --k) {
    const auto reached = by_ert(a, k);
    if (reached.size() >= 2) return ert_comparison(a, *reached[0], *reached[1], k) + ".";
  }
  // Here at most one optimizer reaches even the loosest target.
  for (int k = kTargetCount - 1; k >= 0; --k) {
    const auto reached = by_ert(a, k);
    if (!reached.empty())
      return "Only " + reached.front()->optimizer + " reaches any target, up to " +
             a.target_names[static_cast<std::size_t>(k)] + " with an ERT of " +
             format_number(reached.front()->targets[static_cast<std::size_t>(k)].ert, 4) +
             " evaluations.";
  }
  return "No optimizer reaches even " + a.target_names[0] + ".";
}

std::string budget_finding(const ProblemAnalysis& a) {
  // The leader (lowest median best-so-far) at each evaluation count of the grid.
  std::map<double, std::pair<double, std::string>> leader;
  for (const OptimizerResults& o : a.optimizers)
    for (const ConvergencePoint& p : o.convergence) {
      auto [it, fresh] = leader.try_emplace(p.evaluations, p.median, o.optimizer);
      if (!fresh && p.median < it->second.first) it->second = {p.median, o.optimizer};
    }
  if (leader.empty()) return "No run recorded a history.";
  const auto last = leader.rbegin();
  const std::string& final_leader = last->second.second;
  auto first_of_lead = last;
  while (std::next(first_of_lead) != leader.rend() &&
         std::next(first_of_lead)->second.second == final_leader)
    ++first_of_lead;
  const std::string end = format_number(last->first, 4) + " evaluations";
  const std::string value = format_j(last->second.first);
  if (first_of_lead == last && std::next(last) != leader.rend())
    return final_leader + " overtakes " + std::next(last)->second.second +
           " only at the end of the budget, " + end + ", with a median best-so-far J of " + value +
           ".";
  return final_leader + " has the lowest median best-so-far J from " +
         format_number(first_of_lead->first, 4) + " evaluations to the end of the budget (" + end +
         "), where it is " + value + ".";
}

std::string statistics_finding(const ProblemAnalysis& a) {
  if (a.comparisons.empty()) return "Only one optimizer ran on " + a.problem + ": nothing to test.";
  const std::string how = " (rank-sum, Holm, " + seeds_phrase(a) + ")";
  if (!a.floor.can_separate())
    return "So few seeds cannot separate any optimizer from " + a.baseline + how + ".";
  std::map<Verdict, std::vector<std::string>> by_verdict;
  for (const OptimizerResults* o : a.by_median())
    if (const Comparison* c = a.comparison_of(o->optimizer))
      by_verdict[c->verdict].push_back(o->optimizer);
  std::vector<std::string> parts;
  const auto are = [](const std::vector<std::string>& v) { return v.size() == 1 ? " is" : " are"; };
  if (!by_verdict[Verdict::won].empty())
    parts.push_back(few_names(by_verdict[Verdict::won]) + are(by_verdict[Verdict::won]) +
                    " significantly lower");
  if (!by_verdict[Verdict::lost].empty())
    parts.push_back(few_names(by_verdict[Verdict::lost]) + are(by_verdict[Verdict::lost]) +
                    " significantly higher");
  if (!by_verdict[Verdict::tie].empty())
    parts.push_back(few_names(by_verdict[Verdict::tie]) + are(by_verdict[Verdict::tie]) +
                    " not significantly different");
  return "Against " + a.baseline + how + ", " + list_names(parts) + ".";
}

std::string cost_finding(const ProblemAnalysis& a) {
  std::vector<const OptimizerResults*> costed;
  for (const OptimizerResults& o : a.optimizers)
    if (o.cost.per_run_s) costed.push_back(&o);
  if (costed.empty()) {
    std::vector<const OptimizerResults*> all;
    for (const OptimizerResults& o : a.optimizers) all.push_back(&o);
    std::stable_sort(all.begin(), all.end(), [](const auto* x, const auto* y) {
      return x->cost.median_wall_s < y->cost.median_wall_s;
    });
    return "The records hold no optimizer cost (an older campaign): wall time per run, which "
           "depends on the campaign, runs from " +
           format_seconds(all.front()->cost.median_wall_s) + " (" + all.front()->optimizer +
           ") to " + format_seconds(all.back()->cost.median_wall_s) + " (" + all.back()->optimizer +
           ").";
  }
  std::stable_sort(costed.begin(), costed.end(), [](const auto* x, const auto* y) {
    return *x->cost.per_run_s < *y->cost.per_run_s;
  });
  const OptimizerResults& cheapest = *costed.front();
  const OptimizerResults& dearest = *costed.back();
  if (costed.size() == 1)
    return cheapest.optimizer + " costs " + format_seconds(*cheapest.cost.per_run_s) +
           " a run (its own CPU time and the problem's).";
  return cheapest.optimizer + " costs the least a run, " +
         format_seconds(*cheapest.cost.per_run_s) + ", and " + dearest.optimizer + " the most, " +
         format_seconds(*dearest.cost.per_run_s) + " (its own CPU time and the problem's).";
}

std::string nominal_flights_finding(const ProblemFlights& flights) {
  if (flights.flown.empty()) return flights.note;
  const FlownGains* best = nullptr;
  const FlownGains* paper = nullptr;
  std::vector<std::string> diverging;
  for (const FlownGains& f : flights.flown) {
    if (f.paper) {
      paper = &f;
      continue;
    }
    if (f.diverges_anywhere()) diverging.push_back(f.label);
    if (!best || f.paper_trajectories_j() < best->paper_trajectories_j()) best = &f;
  }
  if (!best) return "No optimizer recorded gains.";
  std::string s = "Flown once nominally on figure8, helix and square, " + best->label +
                  "'s best gains have the lowest summed J, " +
                  format_j(best->paper_trajectories_j());
  if (paper) s += " (the paper's gains " + format_j(paper->paper_trajectories_j()) + ")";
  if (!diverging.empty())
    s += "; " + few_names(diverging) + (diverging.size() == 1 ? " diverges" : " diverge");
  return s + ".";
}

std::string paper_figures_finding(const ProblemFlights& flights) {
  if (flights.flown.empty()) return flights.note;
  std::vector<std::string> parts;
  for (const std::string& scenario : kPaperTrajectories) {
    const FlownGains* best = nullptr;
    for (const FlownGains& f : flights.flown)
      if (!best || f.traces.at(scenario).j < best->traces.at(scenario).j) best = &f;
    parts.push_back(scenario + " " + best->label + " (J " + format_j(best->traces.at(scenario).j) +
                    ")");
  }
  return "Closest tracking on the paper's trajectories: " + list_names(parts) + ".";
}

std::string problem_finding(const ProblemAnalysis& a) {
  const std::vector<const OptimizerResults*> ranked = a.by_median();
  const std::string budget = "budget " + format_number(a.max_budget, 6);
  if (ranked.size() > 1 && !a.floor.can_separate())
    return seeds_phrase(a) + " cannot separate the " + std::to_string(ranked.size()) +
           " optimizers on " + a.problem + " (" + budget + ")";
  return ranked.front()->optimizer + " has the lowest median final J on " + a.problem + " (" +
         seeds_phrase(a) + ", " + budget + ")";
}

std::string profile_finding(const ProfileSet& set) {
  const std::size_t middle = set.by_tolerance.size() / 2;
  const ConvergenceTimes& t = set.by_tolerance.at(middle);
  const std::size_t pairs = set.pairs.size();
  std::size_t best = 0;
  std::vector<std::size_t> passed(set.solvers.size()), fastest(set.solvers.size());
  for (std::size_t s = 0; s < set.solvers.size(); ++s) {
    const double all = data_profile_at(t, s, std::numeric_limits<double>::infinity());
    passed[s] = static_cast<std::size_t>(std::lround(all * static_cast<double>(pairs)));
    fastest[s] = static_cast<std::size_t>(
        std::lround(performance_profile_at(t, s, 1.0) * static_cast<double>(pairs)));
    if (passed[s] > passed[best] || (passed[s] == passed[best] && fastest[s] > fastest[best]))
      best = s;
  }
  const std::string tau = "tau = " + format_tolerance(t.tau);
  if (passed[best] == 0) return "At " + tau + " no optimizer passes the convergence test.";
  return "At " + tau + ", " + set.solvers[best] + " passes the convergence test on the most " +
         "(problem, seed) pairs, " + std::to_string(passed[best]) + " of " + std::to_string(pairs) +
         ", and is the fastest to pass on " + std::to_string(fastest[best]) + " of the " +
         std::to_string(pairs) + ".";
}

std::string ranking_finding(const std::vector<ProblemAnalysis>& problems,
                            const std::optional<CrossProblemRanking>& ranking) {
  if (!ranking) {
    const ProblemAnalysis& only = problems.front();
    return "One problem, " + only.problem + ": no ranking across problems.";
  }
  const std::string over = " over " + std::to_string(ranking->problems) + " problems";
  const std::string of = std::to_string(ranking->optimizers.size()) + " optimizers";
  if (!significant(ranking->smallest_p))
    return "Friedman's test" + over + " cannot separate the " + of + " (its smallest p is " +
           format_p(ranking->smallest_p) + ").";
  return ranking->optimizers.front() + " has the best Friedman mean rank" + over + ", " +
         format_number(ranking->mean_ranks.front(), 3) + " (1 is the lowest J of " + of + "); " +
         p_in_words(ranking->p_value) + ".";
}

}  // namespace quadtune::reports
