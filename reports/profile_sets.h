#pragma once

// The report's data and performance profiles (reports/dfo_profiles.h) over a set of a campaign's
// problems. Moré and Wild's "problem" is here a (problem, seed) pair, as the derivative-free
// literature does with random starts: each repetition of the campaign is one element of P, and
// f_L is the best J any optimizer found in that repetition of that problem. A campaign with a
// seed count gives each optimizer its own derived seed in repetition r, so the pair is
// (problem, repetition); with a seed list (or records without a repetition) it is (problem, seed).

#include <string>
#include <vector>

#include "quadtune/reports/campaign_data.h"
#include "quadtune/reports/dfo_profiles.h"

namespace quadtune::reports {

struct ProfileSet {
  std::string name;                            // a problem, or "all problems"
  std::vector<std::string> solvers;            // the campaign's optimizers, in its order
  std::vector<ProfileProblem> pairs;           // one per (problem, repetition)
  std::vector<ConvergenceTimes> by_tolerance;  // one per kProfileTolerances entry
};

ProfileSet profile_set(const CampaignData& data, const std::vector<std::string>& problems,
                       const std::string& name);

}  // namespace quadtune::reports
