#pragma once

// The one-sentence findings that open the report's headings, each computed from the data
// (nothing here is a fixed verdict). Each says what was measured, over how many seeds, and
// whether a difference is significant; where the seeds are too few for any difference to be
// significant (reports/significance.h), a finding names no winner.

#include <optional>
#include <string>
#include <vector>

#include "quadtune/reports/analysis.h"
#include "quadtune/reports/flights.h"
#include "quadtune/reports/profile_sets.h"

namespace quadtune::reports {

std::string accuracy_finding(const ProblemAnalysis& analysis);
std::string target_finding(const ProblemAnalysis& analysis);
std::string budget_finding(const ProblemAnalysis& analysis);
std::string statistics_finding(const ProblemAnalysis& analysis);
std::string cost_finding(const ProblemAnalysis& analysis);
std::string nominal_flights_finding(const ProblemFlights& flights);
std::string paper_figures_finding(const ProblemFlights& flights);
std::string problem_finding(const ProblemAnalysis& analysis);
// At the middle tolerance, the optimizer that passes the convergence test on the most pairs.
std::string profile_finding(const ProfileSet& set);
std::string ranking_finding(const std::vector<ProblemAnalysis>& problems,
                            const std::optional<CrossProblemRanking>& ranking);

// "pso and ga", "a, b and c".
std::string list_names(const std::vector<std::string>& names);
// "10 seeds" or "3 to 10 seeds", the runs of a problem's optimizers.
std::string seeds_phrase(const ProblemAnalysis& analysis);

}  // namespace quadtune::reports
