#include "quadtune/reports/profile_sets.h"

#include <map>
#include <utility>

namespace quadtune::reports {

ProfileSet profile_set(const CampaignData& data, const std::vector<std::string>& problems,
                       const std::string& name) {
  ProfileSet set;
  set.name = name;
  set.solvers = data.optimizers;
  std::map<std::string, std::size_t> solver_index;
  for (std::size_t s = 0; s < set.solvers.size(); ++s) solver_index[set.solvers[s]] = s;
  for (const std::string& problem : problems) {
    // The pairs of this problem in the order of their repetition (or seed).
    std::map<unsigned long long, std::size_t> pair_of;
    for (const RunRecord& r : data.records) {
      if (r.problem != problem) continue;
      const auto solver = solver_index.find(r.optimizer);
      if (solver == solver_index.end()) continue;
      const unsigned long long key = r.repetition ? *r.repetition : r.seed;
      auto [it, fresh] = pair_of.try_emplace(key, set.pairs.size());
      if (fresh) {
        ProfileProblem p;
        p.name = problem + " " + (r.repetition ? "repetition " : "seed ") + std::to_string(key);
        p.runs.resize(set.solvers.size());
        set.pairs.push_back(std::move(p));
      }
      ProfileProblem& p = set.pairs[it->second];
      p.dimension = std::max(p.dimension, r.best_x.size());
      RunHistory run;
      run.improvements = r.history;
      run.evaluations = r.evaluations;
      run.seconds = r.wall_s;
      p.runs[solver->second] = std::move(run);
    }
  }
  for (double tau : kProfileTolerances)
    set.by_tolerance.push_back(convergence_times(set.pairs, tau));
  return set;
}

}  // namespace quadtune::reports
