#include "reports/findings.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "reports/format.h"
#include "reports/tables.h"

namespace quadtune::reports {
namespace {

std::string list_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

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

}  // namespace

std::vector<const OptimizerResults*> by_median_j(const ProblemAnalysis& a) {
  std::vector<const OptimizerResults*> out;
  for (const OptimizerResults& o : a.optimizers) out.push_back(&o);
  std::stable_sort(out.begin(), out.end(), [](const auto* x, const auto* y) {
    return x->accuracy.median < y->accuracy.median;
  });
  return out;
}

std::string accuracy_finding(const ProblemAnalysis& a) {
  const std::vector<const OptimizerResults*> ranked = by_median_j(a);
  const OptimizerResults& best = *ranked.front();
  std::string s =
      best.optimizer + " has the lowest median final J, " + format_j(best.accuracy.median);
  const OptimizerResults* reference = a.find(kReferenceOptimizer);
  if (reference && reference != &best && best.accuracy.median > 0)
    s += ", " + format_ratio(reference->accuracy.median / best.accuracy.median) + " below " +
         kReferenceOptimizer + "'s " + format_j(reference->accuracy.median);
  else if (ranked.size() > 1)
    s += ", against " + format_j(ranked[1]->accuracy.median) + " for " + ranked[1]->optimizer;
  std::vector<std::string> diverging;
  for (const OptimizerResults& o : a.optimizers)
    if (o.accuracy.diverged_rate > 0) diverging.push_back(o.optimizer);
  if (!diverging.empty()) s += "; diverged best points: " + list_names(diverging);
  return s + ".";
}

std::string target_finding(const ProblemAnalysis& a) {
  // The tightest target at which fpa and another optimizer both succeed, else the tightest that two
  // optimizers reach, else the tightest that any reaches.
  for (int k = kTargetCount - 1; k >= 0; --k) {
    const auto reached = by_ert(a, k);
    const auto reference = std::find_if(reached.begin(), reached.end(), [](const auto* o) {
      return o->optimizer == kReferenceOptimizer;
    });
    if (reference == reached.end() || reached.size() < 2) continue;
    if (reached.front() != *reference)
      return ert_comparison(a, *reached.front(), **reference, k) + ".";
    return ert_comparison(a, **reference, *reached[1], k) + ".";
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
  if (!a.has_reference)
    return std::string(kReferenceOptimizer) +
           " did not run on this problem, so no optimizer is "
           "tested against it.";
  if (a.comparisons.empty())
    return std::string(kReferenceOptimizer) + " is the only optimizer on this problem.";
  std::map<Verdict, std::vector<std::string>> by_verdict;
  for (const Comparison& c : a.comparisons) by_verdict[c.verdict].push_back(c.optimizer);
  std::vector<std::string> parts;
  const auto verb = [&](Verdict v, const char* one, const char* several) {
    return std::string(by_verdict[v].size() == 1 ? one : several);
  };
  if (!by_verdict[Verdict::won].empty())
    parts.push_back(list_names(by_verdict[Verdict::won]) + verb(Verdict::won, " beats ", " beat ") +
                    kReferenceOptimizer);
  if (!by_verdict[Verdict::lost].empty())
    parts.push_back(list_names(by_verdict[Verdict::lost]) +
                    verb(Verdict::lost, " loses to ", " lose to ") + kReferenceOptimizer);
  if (!by_verdict[Verdict::tie].empty())
    parts.push_back(list_names(by_verdict[Verdict::tie]) +
                    (by_verdict[Verdict::tie].size() == 1 ? " is" : " are") +
                    " not significantly different from " + kReferenceOptimizer);
  std::string s = "At " + format_number(kSignificance) + " after Holm's correction, ";
  for (std::size_t i = 0; i < parts.size(); ++i)
    s += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  return s + ".";
}

std::string cost_finding(const ProblemAnalysis& a, const BenchmarkFile* bench) {
  std::vector<EvaluationCost> costs = evaluation_costs(a, bench);
  std::stable_sort(costs.begin(), costs.end(),
                   [](const auto& x, const auto& y) { return x.seconds < y.seconds; });
  const EvaluationCost& cheapest = costs.front();
  const EvaluationCost& dearest = costs.back();
  const std::string source = cheapest.from_benchmark && dearest.from_benchmark
                                 ? "Google Benchmark"
                                 : "the records' wall time";
  if (costs.size() == 1)
    return cheapest.optimizer + " costs " + format_seconds(cheapest.seconds) +
           " per evaluation (from " + source + ").";
  return cheapest.optimizer + " is the cheapest per evaluation at " +
         format_seconds(cheapest.seconds) + " and " + dearest.optimizer + " the dearest at " +
         format_seconds(dearest.seconds) + " (from " + source + ").";
}

std::string generalisation_finding(const ProblemFlights& flights) {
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
    if (!best || f.held_out_j() < best->held_out_j()) best = &f;
  }
  if (!best) return "No optimizer recorded gains.";
  std::string s = best->label +
                  "'s best gains have the lowest held-out J (figure8 + helix + square), " +
                  format_j(best->held_out_j());
  if (paper) s += ", against " + format_j(paper->held_out_j()) + " for the paper's gains";
  if (!diverging.empty())
    s += "; " + list_names(diverging) + (diverging.size() == 1 ? " diverges" : " diverge") +
         " on at least one trajectory";
  else
    s += "; no best gains diverge";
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
  const std::vector<const OptimizerResults*> ranked = by_median_j(a);
  std::string s = "By median final J over seeds: ";
  for (std::size_t i = 0; i < ranked.size(); ++i) s += (i ? " < " : "") + ranked[i]->optimizer;
  return s;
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
    const auto ranked = by_median_j(only);
    return ranked.front()->optimizer + " ranks first on " + only.problem + " by median final J (" +
           format_j(ranked.front()->accuracy.median) + ")";
  }
  std::size_t first = 0;
  for (std::size_t i = 1; i < ranking->mean_ranks.size(); ++i)
    if (ranking->mean_ranks[i] < ranking->mean_ranks[first]) first = i;
  return ranking->optimizers[first] + " has the best Friedman mean rank over " +
         std::to_string(ranking->problems) + " problems, " +
         format_number(ranking->mean_ranks[first], 3) + " of " +
         std::to_string(ranking->optimizers.size()) +
         ", Friedman p = " + format_p(ranking->p_value);
}

}  // namespace quadtune::reports
