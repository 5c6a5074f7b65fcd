#pragma once

// `quadtune report`: reads a campaign directory (and optionally Google Benchmark JSON) and writes
// REPORTDIR/index.html, REPORTDIR/report.md and REPORTDIR/figures/*.svg (docs/reports.md).
// The report is assembled in a sibling folder and renamed into place only when complete, so a
// failure never leaves half a report.

#include <filesystem>
#include <string>
#include <vector>

#include "quadtune/reports/evaluation_timer.h"
#include "quadtune/reports/flight_traces.h"

namespace quadtune::reports {

struct ReportOptions {
  std::filesystem::path campaign_dir;
  std::filesystem::path out_dir;     // empty: campaign_dir / "report"
  std::filesystem::path bench_path;  // empty: no Google Benchmark file
  std::string gnuplot = "gnuplot";   // the gnuplot executable
  std::string baseline;              // empty: fpa where it ran, else the best by median J
  bool all_pairs = false;            // also every pair of optimizers, Holm over all pairs

  // An empty string when usable, or a one-line reason why not.
  std::string validate() const;
  std::filesystem::path report_dir() const;
};

struct ReportOutcome {
  std::filesystem::path index_html, markdown;
  std::size_t figures = 0;
  std::vector<std::string> warnings;  // one line each (e.g. a corrupt record skipped)
};

// Throws std::invalid_argument with one line for bad input (options, a missing or unusable
// campaign, a bad --bench file, a --baseline that did not run, a REPORTDIR that holds something
// other than a report) and std::runtime_error when gnuplot or the file system fails. `timer`
// times the problems' own cost per evaluation where the --bench file does not (may be null: then
// the cost table leaves those paths unknown).
ReportOutcome write_report(const ReportOptions& options, const FlightSimulator& simulator,
                           const EvaluationTimer* timer = nullptr);

}  // namespace quadtune::reports
