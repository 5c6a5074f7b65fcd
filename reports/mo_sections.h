#pragma once

// The report's part for one multi-objective problem (docs/multi-objective.md), from the numbers of
// reports/mo_analysis.h: a section per view, each opening with a finding computed from the data.
//
//   hypervolume      the ranking by median final hypervolume, with each optimizer's rank-sum test
//                    against the baseline (Holm-corrected);
//   attainment       each optimizer's median attainment surface with its 25-75% band (figure);
//   hypervolume gap  runtime ECDFs of the gap to the reference front, bbob-biobj's view (figure);
//   test set         the held-out test of the front's three points (best J, best effort, knee):
//                    does a lower effort buy survival?
//
// report.cpp hooks them in; the figures are drawn through `render`.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "quadtune/reports/document.h"
#include "quadtune/reports/figures.h"
#include "quadtune/reports/mo_analysis.h"

namespace quadtune::reports {

// Draws a figure into figures/<name>.svg and returns it with its caption.
using RenderFigure = std::function<Figure(const GnuplotFigure&, const std::string& name,
                                          const std::string& caption)>;

// The problem's sections: one at level 2, then the four at level 3. `colours` holds a colour per
// optimizer label.
std::vector<Section> multi_objective_sections(const MultiObjectiveAnalysis& analysis,
                                              const std::map<std::string, std::string>& colours,
                                              const RenderFigure& render);

Table hypervolume_table(const MultiObjectiveAnalysis& analysis);
Table front_test_table(const MultiObjectiveAnalysis& analysis);
std::string hypervolume_finding(const MultiObjectiveAnalysis& analysis);
// The test-set answer: the pooled median failure rates of the three points, and whether the
// lower-effort points fail less.
std::string front_test_finding(const MultiObjectiveAnalysis& analysis);

}  // namespace quadtune::reports
