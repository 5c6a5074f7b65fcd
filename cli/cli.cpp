#include "cli/cli.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>

#include "cli/command.h"
#include "util/join.h"
#ifdef QUADTUNE_HAVE_MPI
#include "campaign/campaign_mpi.h"
#endif

namespace quadtune {
namespace cli {

ErrorReport describe_error(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const UsageError& e) {
    return {kExitUsage, std::string("quadtune: ") + e.what()};
  } catch (const std::invalid_argument& e) {
    return {kExitUsage, std::string("quadtune: ") + e.what()};
  } catch (const std::bad_alloc&) {
    // The checks before allocation should leave none (README, "What quadtune guarantees").
    return {kExitUsage, "quadtune: the numbers given need more memory than there is"};
  } catch (const std::length_error&) {
    return {kExitUsage, "quadtune: the numbers given need more memory than there is"};
  } catch (const std::exception& e) {
    return {1, std::string("quadtune: error: ") + e.what()};
  } catch (...) {
    return {1, "quadtune: error: unknown error"};
  }
}

}  // namespace cli

namespace {

// Prints a command-line error and returns the usage status. Under an MPI launcher every rank
// parses the same arguments and fails alike, so only rank 0 prints; the others wait a moment
// before exiting, since mpirun aborts the job at the first non-zero exit status and could kill
// rank 0 before its line is out.
int usage_error(const std::string& line) {
#ifdef QUADTUNE_HAVE_MPI
  if (mpi::launcher_rank() != 0) {
    std::this_thread::sleep_for(std::chrono::seconds(2));
    return cli::kExitUsage;
  }
#endif
  std::cerr << line << '\n';
  return cli::kExitUsage;
}

}  // namespace

int run_cli(int argc, char** argv, const OptimizerRegistry& registry) {
  using namespace cli;
  CLI::App app{"quadtune: a benchmark suite for optimizers that tune a quadrotor's PID gains"};
  app.require_subcommand(1);
  CommandAction action;
  add_list_command(app, action, registry);
  add_simulate_command(app, action);
  add_tune_command(app, action, registry);
  add_campaign_command(app, action, registry);
  add_report_command(app, action);
  add_export_command(app, action);
  add_variants_command(app, action);

  if (argc > 1 && argv[1][0] != '-') {
    const auto subcommands = app.get_subcommands([](const CLI::App*) { return true; });
    const bool known = std::any_of(subcommands.begin(), subcommands.end(),
                                   [&](const CLI::App* sub) { return sub->get_name() == argv[1]; });
    if (!known)
      return usage_error(
          std::string("quadtune: unknown command '") + argv[1] + "' (valid: " +
          join_names(subcommands, [](const CLI::App* sub) { return sub->get_name(); }) + ")");
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    return usage_error(std::string("quadtune: ") + e.what() + " (see --help)");
  }

  try {
    return action();
  } catch (const std::exception&) {
    const ErrorReport report = describe_error(std::current_exception());
    std::cerr << report.line << '\n';
    return report.status;
  }
}

}  // namespace quadtune
