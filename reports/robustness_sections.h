#pragma once

// The report's robustness part (docs/reports.md) as sections: its tables and the findings that
// open their headings, from the numbers of reports/robustness.h. report.cpp adds the box plot.

#include <map>
#include <string>
#include <vector>

#include "quadtune/reports/document.h"
#include "quadtune/reports/figures.h"
#include "quadtune/reports/robustness.h"

namespace quadtune::reports {

// The ranking (with its tests against the baseline), the failure rate per trajectory, and effort
// and saturation: three sections at level 3, the ranking first.
std::vector<Section> robustness_sections(const ProblemRobustness& robustness);
// The one line for a quadrotor problem whose records hold no held_out (an older campaign).
Section no_held_out_section(const std::string& problem);
// The headline: the gains trained on step and on every robust problem, on the same test set.
Section training_section(const TrainingComparison& comparison);

// Test-set J (the survivors' mean over the four trajectories) per seed, one box per optimizer in
// rank order; an optimizer without a single seed with survivors everywhere is left out.
std::vector<BoxSeries> test_j_boxes(const ProblemRobustness& robustness,
                                    const std::map<std::string, std::string>& colours);

Table robustness_ranking_table(const ProblemRobustness& robustness);
Table failure_table(const ProblemRobustness& robustness);
Table effort_table(const ProblemRobustness& robustness);
// Pooled over every optimizer and seed: one row per training problem.
Table training_table(const TrainingComparison& comparison);
// Per optimizer: each training problem's median failure rate and J, and the pairs' tests.
Table training_optimizer_table(const TrainingComparison& comparison);

std::string robustness_finding(const ProblemRobustness& robustness);
std::string failure_finding(const ProblemRobustness& robustness);
std::string effort_finding(const ProblemRobustness& robustness);
std::string training_finding(const TrainingComparison& comparison);

// "3.1% [0%, 9.4%]": a failure rate with its bootstrap interval.
std::string rate_with_interval(double rate, const Interval& interval);

}  // namespace quadtune::reports
