#pragma once

// The report's tables, from the numbers of reports/analysis.h.

#include <optional>
#include <string>
#include <vector>

#include "quadtune/reports/analysis.h"
#include "quadtune/reports/document.h"
#include "quadtune/reports/flights.h"

namespace quadtune::reports {

Table accuracy_table(const ProblemAnalysis& analysis);
Table target_table(const ProblemAnalysis& analysis);
// Every optimizer against the problem's baseline.
Table comparison_table(const ProblemAnalysis& analysis);
// The --all-pairs matrix: a row and a numbered column per optimizer, by median J.
Table pairwise_table(const PairwiseMatrix& matrix, const std::string& what);
Table cost_table(const ProblemAnalysis& analysis);
// The problem's own cost per evaluation on each path, and where each number came from.
std::string problem_cost_note(const ProblemCosts& costs);
Table nominal_flights_table(const ProblemFlights& flights);
Table ranking_table(const CrossProblemRanking& ranking);

// Where the targets' base comes from: f_ref from the reference file, or the campaign's f*.
std::string reference_sentence(const ProblemAnalysis& analysis);

// Drops the columns (after the first) whose every cell is one of `empty` (e.g. "no survivor"),
// and says which in the caption: a wide table that is mostly nothing reads better without them.
void drop_empty_columns(Table& table, const std::vector<std::string>& empty);
// The same for rows whose every cell after the first is one of `empty`: named in the caption.
void drop_empty_rows(Table& table, const std::vector<std::string>& empty);

}  // namespace quadtune::reports
