#pragma once

// The `quadtune` subcommands. Each add_*_command registers its CLI11 subcommand and, when that
// subcommand is chosen, stores what to run in `action`. Bad input is reported as one line on
// stderr with exit status 2 (docs/cli.md): a command signals it by throwing UsageError or
// std::invalid_argument.

#include <exception>
#include <functional>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "quadtune/optimizers/registry.h"

namespace quadtune {
struct MpiBackend;  // campaign/campaign_mpi.h
}  // namespace quadtune

namespace quadtune::cli {

inline constexpr int kExitUsage = 2;

using CommandAction = std::function<int()>;

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What run_cli reports for an error a command threw: the exit status (kExitUsage for a
// UsageError or std::invalid_argument, otherwise 1) and the one line for stderr.
struct ErrorReport {
  int status = 1;
  std::string line;
};
ErrorReport describe_error(const std::exception_ptr& error);

void add_list_command(CLI::App& app, CommandAction& action, const OptimizerRegistry& registry);
void add_simulate_command(CLI::App& app, CommandAction& action);
void add_tune_command(CLI::App& app, CommandAction& action, const OptimizerRegistry& registry);
// `mpi_backend`: how a campaign runs under an MPI launcher (null: as a single process; cli/cli.h).
void add_campaign_command(CLI::App& app, CommandAction& action, const OptimizerRegistry& registry,
                          const MpiBackend* mpi_backend);
void add_report_command(CLI::App& app, CommandAction& action);
void add_export_command(CLI::App& app, CommandAction& action);
void add_variants_command(CLI::App& app, CommandAction& action);

}  // namespace quadtune::cli
