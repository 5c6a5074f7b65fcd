// `quadtune report DIR [--out REPORTDIR] [--bench BENCH.json] [--baseline NAME] [--all-pairs]`
// (docs/cli.md and docs/reports.md): the comparison report of a campaign directory, REPORTDIR
// defaulting to DIR/report.

#include <fmt/core.h>

#include <iostream>
#include <memory>
#include <string>

#include "quadtune/cli/command.h"
#include "quadtune/cli/report_flights.h"
#include "quadtune/reports/report.h"

namespace quadtune::cli {
namespace {

int run_report(const reports::ReportOptions& options) {
  const QuadrotorFlights flights;
  const ProblemTimer timer;
  const reports::ReportOutcome outcome = reports::write_report(options, flights, &timer);
  for (const std::string& warning : outcome.warnings)
    std::cerr << "quadtune report: warning: " << warning << '\n';
  // The one line on stdout, so that scripts can open it: the report's page.
  fmt::print("{}\n", outcome.index_html.string());
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<reports::ReportOptions>();
  CLI::App* report = app.add_subcommand(
      "report",
      "Write the comparison report of a campaign: REPORTDIR/index.html, report.md and "
      "figures/*.svg; prints the path of index.html");
  report
      ->add_option("dir", options->campaign_dir,
                   "Campaign directory (campaign.json and results.jsonl)")
      ->required();
  report->add_option("--out", options->out_dir, "Report directory (default: DIR/report)");
  report->add_option("--bench", options->bench_path,
                     "Google Benchmark JSON from quadtune-bench --benchmark_out=F "
                     "--benchmark_out_format=json: the problems' cost per evaluation on each "
                     "path, where it measured them (else the report times them)");
  report->add_option("--baseline", options->baseline,
                     "Optimizer every other is tested against (default: fpa where it ran, else "
                     "the one with the lowest median final J)");
  report->add_flag("--all-pairs", options->all_pairs,
                   "Also test every pair of optimizers (Holm over all pairs), as a compact matrix");
  report->callback([&action, options] { action = [options] { return run_report(*options); }; });
}

}  // namespace quadtune::cli
