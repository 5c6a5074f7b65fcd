#pragma once

// The one-sentence findings that open the report's headings, each computed from the data
// (nothing here is a fixed verdict).

#include <optional>
#include <string>
#include <vector>

#include "reports/analysis.h"
#include "reports/benchmark_data.h"
#include "reports/flights.h"
#include "reports/profile_sets.h"

namespace quadtune::reports {

std::string accuracy_finding(const ProblemAnalysis& analysis);
std::string target_finding(const ProblemAnalysis& analysis);
std::string budget_finding(const ProblemAnalysis& analysis);
std::string statistics_finding(const ProblemAnalysis& analysis);
std::string cost_finding(const ProblemAnalysis& analysis, const BenchmarkFile* bench);
std::string generalisation_finding(const ProblemFlights& flights);
std::string paper_figures_finding(const ProblemFlights& flights);
std::string problem_finding(const ProblemAnalysis& analysis);
// At the middle tolerance, the optimizer that passes the convergence test on the most pairs.
std::string profile_finding(const ProfileSet& set);
std::string ranking_finding(const std::vector<ProblemAnalysis>& problems,
                            const std::optional<CrossProblemRanking>& ranking);

// The optimizers of a problem from the lowest median final J to the highest.
std::vector<const OptimizerResults*> by_median_j(const ProblemAnalysis& analysis);

}  // namespace quadtune::reports
