// `quadtune export DIR --format ioh|coco|csv|bbob-biobj --out OUTDIR` (docs/cli.md): a
// campaign's runs in IOHprofiler's, COCO's (single- or bi-objective) or a long CSV format
// (reports/export.h).

#include <fmt/core.h>

#include <iostream>
#include <memory>
#include <string>

#include "quadtune/cli/command.h"
#include "quadtune/reports/export.h"

namespace quadtune::cli {
namespace {

int run_export(const reports::ExportOptions& options) {
  const reports::ExportOutcome outcome = reports::export_campaign(options);
  for (const std::string& warning : outcome.warnings)
    std::cerr << "quadtune export: warning: " << warning << '\n';
  // The one line on stdout: the folder written.
  fmt::print("{}\n", outcome.out_dir.string());
  return 0;
}

}  // namespace

void add_export_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<reports::ExportOptions>();
  CLI::App* command = app.add_subcommand(
      "export",
      "Write a campaign's runs for IOHanalyzer (ioh), COCO's cocopp (coco) or as one long CSV "
      "table (csv) into a new OUTDIR; prints OUTDIR");
  command
      ->add_option("dir", options->campaign_dir,
                   "Campaign directory (campaign.json and results.jsonl)")
      ->required();
  command->add_option("--format", options->format, "ioh, coco, csv or bbob-biobj")->required();
  command->add_option("--out", options->out_dir, "Output directory (new or empty)")->required();
  command->callback([&action, options] { action = [options] { return run_export(*options); }; });
}

}  // namespace quadtune::cli
