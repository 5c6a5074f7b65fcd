// `quadtune campaign [CONFIG.json] --out DIR [--jobs N] [--lane-sharing on|off]` (docs/cli.md): the
// optimizer x problem x seed grid, resumable; under mpirun, spread over the ranks
// (campaign/campaign_mpi.h). SIGINT or SIGTERM stops it: no new cell starts, the cells in flight
// are abandoned at their next evaluation, and it exits with 128 + the signal's number after saying
// how to resume.

#include <fmt/core.h>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "quadtune/campaign/campaign.h"
#include "quadtune/cli/command.h"
#include "quadtune/cli/stop_signals.h"
#include "quadtune/util/file_text.h"
#ifdef QUADTUNE_HAVE_MPI
#include "quadtune/campaign/campaign_mpi.h"
#endif

namespace quadtune::cli {
namespace {

struct CampaignOptions {
  std::string config_path;
  std::string out_dir;
  std::string jobs = "1";
  std::string lane_sharing = "on";
  bool quiet = false;
};

bool parse_lane_sharing(const std::string& text) {
  if (text == "on") return true;
  if (text == "off") return false;
  throw UsageError("--lane-sharing must be on or off, got '" + text + "'");
}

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

// The summary on stdout: that the campaign finished, or that a signal stopped it, and then on
// stderr how to resume it. Returns the exit status: 0, or 128 + the signal's number.
int report_outcome(const CampaignOutcome& outcome, const CampaignOptions& options) {
  const std::string results = (std::filesystem::path(options.out_dir) / "results.jsonl").string();
  if (!outcome.interrupted_by) {
    fmt::print("campaign: {} cells ({} already done, {} run) in {:.1f} s; results in {}\n",
               outcome.total_cells, outcome.already_done, outcome.ran, outcome.wall_seconds,
               results);
    return 0;
  }
  const std::size_t done = outcome.already_done + outcome.ran;
  fmt::print(
      "campaign: interrupted by {} after {:.1f} s: {} of {} cells done ({} run now), {} "
      "left; results so far in {}\n",
      signal_name(outcome.interrupted_by), outcome.wall_seconds, done, outcome.total_cells,
      outcome.ran, outcome.total_cells - done, results);
  std::fflush(stdout);
  fmt::print(stderr,
             "quadtune campaign: stopped by {}: {} of {} cells are in {}, which ends at its last "
             "complete record (the cells in flight were abandoned); to resume, run: quadtune "
             "campaign {}--out {} --jobs {}\n",
             signal_name(outcome.interrupted_by), done, outcome.total_cells, results,
             options.config_path.empty() ? "" : options.config_path + " ", options.out_dir,
             options.jobs);
  return 128 + outcome.interrupted_by;
}

int run_campaign_command(const CampaignOptions& options, const OptimizerRegistry& registry) {
  const std::size_t jobs = parse_jobs(options.jobs);
  const bool lane_sharing = parse_lane_sharing(options.lane_sharing);
  const CampaignConfig config = load_config(options.config_path, registry);
  const StopSignals signals;
  return report_outcome(
      run_campaign(config, registry,
                   {options.out_dir, jobs, !options.quiet, 0, &signals.caught(), lane_sharing},
                   std::cerr),
      options);
}

#ifdef QUADTUNE_HAVE_MPI
// Under an MPI launcher (campaign/campaign_mpi.h). Every rank parses the arguments and the
// config, and the ranks agree on the first failure before going on, so that bad input gives every
// rank the same exit status, one line from rank 0, and no rank waits for another.
int run_campaign_command_mpi(const CampaignOptions& options, const OptimizerRegistry& registry,
                             const MpiBackend& backend) {
  const mpi::Session session(backend);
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

  const StopSignals signals;
  std::size_t jobs = 0;
  bool lane_sharing = true;
  CampaignConfig config;
  attempt([&] {
    jobs = parse_jobs(options.jobs);
    lane_sharing = parse_lane_sharing(options.lane_sharing);
    config = load_config(options.config_path, registry);
  });
  failure = backend.agree(failure);
  CampaignOutcome outcome;
  if (!failure)
    attempt([&] {
      outcome = backend.run_campaign(
          config, registry,
          {options.out_dir, jobs, !options.quiet && writer, 0, &signals.caught(), lane_sharing},
          std::cerr);
    });
  if (failure) {
    if (writer)
      std::cerr << failure->message
                << (failure->rank > 0 ? " (on MPI rank " + std::to_string(failure->rank) + ")" : "")
                << '\n';
    return failure->status;
  }
  if (!writer) return outcome.interrupted_by ? 128 + outcome.interrupted_by : 0;
  return report_outcome(outcome, options);
}
#endif

}  // namespace

void add_campaign_command(CLI::App& app, CommandAction& action, const OptimizerRegistry& registry,
                          const MpiBackend* mpi_backend) {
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
                   "Cores simulating (per rank under mpirun): cells run in parallel, one thread "
                   "each, or with lane sharing many more cells share the cores")
      ->capture_default_str();
  campaign
      ->add_option("--lane-sharing", options->lane_sharing,
                   "on|off: cells that evaluate one point at a time (nlopt:*, small populations) "
                   "run their points together in the SIMD lanes; the records are the same either "
                   "way")
      ->capture_default_str();
  campaign->add_flag("--quiet", options->quiet, "No progress on stderr");
  campaign->callback([&action, &registry, options, mpi_backend] {
    action = [options, &registry, mpi_backend] {
#ifdef QUADTUNE_HAVE_MPI
      if (mpi_backend && mpi_backend->launched())
        return run_campaign_command_mpi(*options, registry, *mpi_backend);
#else
      (void)mpi_backend;
#endif
      return run_campaign_command(*options, registry);
    };
  });
}

}  // namespace quadtune::cli
