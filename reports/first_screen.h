#pragma once

// The page's first screen (docs/reports.md): per problem, who is best, by how much, whether that is
// significant, at what cost, and whether the best's gains survive the test set; then one short
// sentence per finding. Everything is drawn from the analyses the sections use.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "quadtune/reports/analysis.h"
#include "quadtune/reports/document.h"
#include "quadtune/reports/robustness.h"

namespace quadtune::reports {

Table answers_table(const std::vector<ProblemAnalysis>& problems,
                    const std::map<std::string, ProblemRobustness>& robustness);

std::vector<std::string> headlines(const std::vector<ProblemAnalysis>& problems,
                                   const std::optional<CrossProblemRanking>& ranking,
                                   const std::optional<TrainingComparison>& training);

}  // namespace quadtune::reports
