// `quadtune campaign [CONFIG.json] --out DIR [--jobs N]` (DESIGN.md section 5): the optimizer x
// problem x seed grid, resumable; under mpirun, spread over the ranks (benchmarks/campaign_mpi.h).

#include <fmt/core.h>

#include <charconv>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "benchmarks/campaign.h"
#include "benchmarks/cli/command.h"
#include "util/file_text.h"
#ifdef QUADTUNE_HAVE_MPI
#include "benchmarks/campaign_mpi.h"
#endif

namespace quadtune::cli {
namespace {

struct CampaignOptions {
  std::string config_path;
  std::string out_dir;
  std::string jobs = "1";
  bool quiet = false;
};

std::size_t parse_jobs(const std::string& text) {
  std::size_t jobs = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), jobs);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || jobs < 1 ||
      jobs > 1024)
    throw UsageError("--jobs must be an integer from 1 to 1024, got '" + text + "'");
  return jobs;
}

CampaignConfig load_config(const std::string& path, const OptimizerRegistry& registry) {
  if (path.empty()) return default_campaign_config(registry);
  const std::optional<std::string> text = read_file_text(path);
  if (!text) throw UsageError("cannot read config file '" + path + "'");
  return parse_campaign_config(*text, registry);
}

void print_summary(const CampaignOutcome& outcome, const std::string& out_dir) {
  fmt::print("campaign: {} cells ({} already done, {} run) in {:.1f} s; results in {}\n",
             outcome.total_cells, outcome.already_done, outcome.ran, outcome.wall_seconds,
             (std::filesystem::path(out_dir) / "results.jsonl").string());
}

int run_campaign_command(const CampaignOptions& options, const OptimizerRegistry& registry) {
  const std::size_t jobs = parse_jobs(options.jobs);
  const CampaignConfig config = load_config(options.config_path, registry);
  print_summary(
      run_campaign(config, registry, {options.out_dir, jobs, !options.quiet, 0}, std::cerr),
      options.out_dir);
  return 0;
}

#ifdef QUADTUNE_HAVE_MPI
// Under an MPI launcher (benchmarks/campaign_mpi.h). Every rank parses the arguments and the
// config, and the ranks agree on the first failure before going on, so that bad input gives every
// rank the same exit status, one line from rank 0, and no rank waits for another.
int run_campaign_command_mpi(const CampaignOptions& options, const OptimizerRegistry& registry) {
  const mpi::Session session;
  const bool writer = session.rank() == 0;
  std::optional<mpi::Failure> failure;
  const auto attempt = [&failure](const std::function<void()>& step) {
    try {
      step();
    } catch (...) {
      const ErrorReport report = describe_error(std::current_exception());
      failure = mpi::Failure{report.status, report.line};
    }
  };

  std::size_t jobs = 0;
  CampaignConfig config;
  attempt([&] {
    jobs = parse_jobs(options.jobs);
    config = load_config(options.config_path, registry);
  });
  failure = mpi::agree(failure);
  CampaignOutcome outcome;
  if (!failure)
    attempt([&] {
      outcome = run_campaign_mpi(config, registry,
                                 {options.out_dir, jobs, !options.quiet && writer, 0}, std::cerr);
    });
  if (failure) {
    if (writer)
      std::cerr << failure->message
                << (failure->rank > 0 ? " (on MPI rank " + std::to_string(failure->rank) + ")" : "")
                << '\n';
    return failure->status;
  }
  if (writer) print_summary(outcome, options.out_dir);
  return 0;
}
#endif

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
  campaign
      ->add_option("--jobs", options->jobs,
                   "Cells run in parallel, one thread each (per rank under mpirun)")
      ->capture_default_str();
  campaign->add_flag("--quiet", options->quiet, "No progress on stderr");
  campaign->callback([&action, &registry, options] {
    action = [options, &registry] {
#ifdef QUADTUNE_HAVE_MPI
      if (mpi::launched()) return run_campaign_command_mpi(*options, registry);
#endif
      return run_campaign_command(*options, registry);
    };
  });
}

}  // namespace quadtune::cli
