#include "quadtune/cli/cli.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "quadtune/campaign/version.h"
#include "quadtune/cli/command.h"
#include "quadtune/util/closest_name.h"
#include "quadtune/util/join.h"
#include "quadtune/util/large_allocations.h"
#ifdef QUADTUNE_HAVE_MPI
#include "quadtune/campaign/campaign_mpi.h"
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
    // The checks before allocation should leave none (docs/guarantees.md).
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

// "quadtune 0.1.0 (git 1a2b3c4d5e6f)".
std::string version_text() {
  return std::string("quadtune ") + QUADTUNE_VERSION + " (git " + git_revision() + ")";
}

// For a command line that does not parse, in our words: the first `--name` that the chosen
// subcommand (or, before one, the tool) has no flag of, with the nearest flag, or a flag of one
// value given twice; nullopt when neither, so that CLI11's own message stands.
std::optional<std::string> flag_error(const CLI::App& app, int argc, char** argv) {
  const CLI::App* command = &app;
  int first = 1;
  if (argc > 1)
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
      if (sub->get_name() == argv[1]) {
        command = sub;
        first = 2;
      }
  const std::string where = command == &app ? "quadtune" : "quadtune " + command->get_name();
  // A subcommand's own flags: the tool's (--version) come before a subcommand only.
  const std::vector<const CLI::Option*> options = command->get_options();
  std::vector<const CLI::Option*> given;
  for (int i = first; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--") break;  // what follows is a value, whatever it looks like
    if (arg.size() < 3 || arg.substr(0, 2) != "--") continue;
    const std::string name(arg.substr(2, arg.find('=') - 2));
    const auto known = std::find_if(options.begin(), options.end(), [&](const CLI::Option* o) {
      const auto& names = o->get_lnames();
      return std::find(names.begin(), names.end(), name) != names.end();
    });
    if (known == options.end()) {
      std::vector<std::string> flags;
      for (const CLI::Option* o : options)
        for (const std::string& n : o->get_lnames()) flags.push_back("--" + n);
      return "quadtune: unknown flag --" + name + " for " + where +
             did_you_mean("--" + name, flags) + " (see " + where + " --help)";
    }
    // One value at most (not a repeatable one such as --set, nor a flag such as --json).
    if ((*known)->get_items_expected_max() == 1) {
      if (std::find(given.begin(), given.end(), *known) != given.end())
        return "quadtune: --" + name + " is given twice to " + where + ": give it once";
      given.push_back(*known);
    }
    // A value in the next argument is not a flag, even if it begins with "--".
    if (arg.find('=') == std::string_view::npos && (*known)->get_items_expected_min() > 0) ++i;
  }
  return std::nullopt;
}

}  // namespace

int run_cli(int argc, char** argv, const OptimizerRegistry& registry, const MpiBackend* mpi) {
  using namespace cli;
  keep_large_allocations_in_the_heap();
  CLI::App app{"quadtune: a benchmark suite for optimizers that tune a quadrotor's PID gains"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text(), "Print quadtune's version and git revision");
  CommandAction action;
  add_list_command(app, action, registry);
  add_simulate_command(app, action);
  add_tune_command(app, action, registry);
  add_campaign_command(app, action, registry, mpi);
  add_report_command(app, action);
  add_export_command(app, action);
  add_variants_command(app, action);

  if (argc > 1 && argv[1][0] != '-') {
    const auto subcommands = app.get_subcommands([](const CLI::App*) { return true; });
    const bool known = std::any_of(subcommands.begin(), subcommands.end(),
                                   [&](const CLI::App* sub) { return sub->get_name() == argv[1]; });
    std::vector<std::string> names;
    for (const CLI::App* sub : subcommands) names.push_back(sub->get_name());
    if (!known)
      return usage_error(std::string("quadtune: unknown command '") + argv[1] + "'" +
                         did_you_mean(argv[1], names) + " (valid: " + join_names(names) + ")");
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    if (const std::optional<std::string> line = flag_error(app, argc, argv))
      return usage_error(*line);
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
