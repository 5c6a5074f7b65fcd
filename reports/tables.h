#pragma once

// The report's tables, from the numbers of reports/analysis.h.

#include <optional>
#include <string>
#include <vector>

#include "reports/analysis.h"
#include "reports/benchmark_data.h"
#include "reports/document.h"
#include "reports/flights.h"

namespace quadtune::reports {

// The problem Google Benchmark's BM_TuneStep runs (bench/quadtune_bench.cpp).
inline constexpr const char* kBenchmarkedProblem = "step";

// Time per evaluation of each optimizer on one problem: from the Google Benchmark file where it
// measured every one of them on this problem, otherwise from the records' wall_s.
struct EvaluationCost {
  std::string optimizer;
  double seconds = 0.0;
  bool from_benchmark = false;
};
std::vector<EvaluationCost> evaluation_costs(const ProblemAnalysis& analysis,
                                             const BenchmarkFile* bench);

Table accuracy_table(const ProblemAnalysis& analysis);
Table target_table(const ProblemAnalysis& analysis);
Table comparison_table(const ProblemAnalysis& analysis);
Table cost_table(const ProblemAnalysis& analysis, const BenchmarkFile* bench);
Table generalisation_table(const ProblemFlights& flights);
Table ranking_table(const CrossProblemRanking& ranking);

std::string verdict_name(Verdict verdict);
// Where the targets' base comes from: f_ref from the reference file, or the campaign's f*.
std::string reference_sentence(const ProblemAnalysis& analysis);

}  // namespace quadtune::reports
