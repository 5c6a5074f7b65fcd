// `quadtune campaign [CONFIG.json] --out DIR [--jobs N]` (DESIGN.md section 5): the optimizer x
// problem x seed grid, resumable.

#include <fmt/core.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "benchmarks/campaign.h"
#include "benchmarks/cli/command.h"

namespace quadtune::cli {
namespace {

struct CampaignOptions {
  std::string config_path;
  std::string out_dir;
  std::string jobs = "1";
  bool quiet = false;
};

int run_campaign_command(const CampaignOptions& options, const OptimizerRegistry& registry) {
  std::size_t jobs = 0;
  const auto [end, error] =
      std::from_chars(options.jobs.data(), options.jobs.data() + options.jobs.size(), jobs);
  if (options.jobs.empty() || error != std::errc() ||
      end != options.jobs.data() + options.jobs.size() || jobs < 1 || jobs > 1024)
    throw UsageError("--jobs must be an integer from 1 to 1024, got '" + options.jobs + "'");

  CampaignConfig config;
  if (options.config_path.empty()) {
    config = default_campaign_config(registry);
  } else {
    std::ifstream in(options.config_path);
    if (!in || std::filesystem::is_directory(options.config_path))
      throw UsageError("cannot read config file '" + options.config_path + "'");
    std::stringstream text;
    text << in.rdbuf();
    config = parse_campaign_config(text.str(), registry);
  }

  const CampaignOutcome outcome =
      run_campaign(config, registry, {options.out_dir, jobs, !options.quiet, 0}, std::cerr);
  fmt::print("campaign: {} cells ({} already done, {} run) in {:.1f} s; results in {}\n",
             outcome.total_cells, outcome.already_done, outcome.ran, outcome.wall_seconds,
             (std::filesystem::path(options.out_dir) / "results.jsonl").string());
  return 0;
}

}  // namespace

void add_campaign_command(CLI::App& app, CommandAction& action, const OptimizerRegistry& registry) {
  auto options = std::make_shared<CampaignOptions>();
  CLI::App* campaign = app.add_subcommand(
      "campaign", "Run the optimizer x problem x seed grid into DIR/results.jsonl (resumable)");
  campaign->add_option("config", options->config_path,
                       "JSON config: optimizers, problems, seeds, budget, seed (default: the "
                       "built-in default campaign)");
  campaign->add_option("--out", options->out_dir, "Directory for campaign.json and results.jsonl")
      ->required();
  campaign->add_option("--jobs", options->jobs, "Cells run in parallel, one thread each")
      ->capture_default_str();
  campaign->add_flag("--quiet", options->quiet, "No progress on stderr");
  campaign->callback([&action, &registry, options] {
    action = [options, &registry] { return run_campaign_command(*options, registry); };
  });
}

}  // namespace quadtune::cli
