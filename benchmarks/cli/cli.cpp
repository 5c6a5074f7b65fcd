#include "benchmarks/cli/cli.h"

#include <algorithm>
#include <iostream>
#include <string>

#include "benchmarks/cli/command.h"
#include "util/join.h"

namespace quadtune {

int run_cli(int argc, char** argv, const OptimizerRegistry& registry) {
  using namespace cli;
  CLI::App app{"quadtune: a benchmark suite for optimizers that tune a quadrotor's PID gains"};
  app.require_subcommand(1);
  CommandAction action;
  add_list_command(app, action, registry);
  add_simulate_command(app, action);
  add_tune_command(app, action, registry);
  add_campaign_command(app, action, registry);

  if (argc > 1 && argv[1][0] != '-') {
    const auto subcommands = app.get_subcommands([](const CLI::App*) { return true; });
    const bool known = std::any_of(subcommands.begin(), subcommands.end(),
                                   [&](const CLI::App* sub) { return sub->get_name() == argv[1]; });
    if (!known) {
      std::cerr << "quadtune: unknown command '" << argv[1] << "' (valid: "
                << join_names(subcommands, [](const CLI::App* sub) { return sub->get_name(); })
                << ")\n";
      return kExitUsage;
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "quadtune: " << e.what() << " (see --help)\n";
    return kExitUsage;
  }

  try {
    return action();
  } catch (const UsageError& e) {
    std::cerr << "quadtune: " << e.what() << '\n';
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "quadtune: " << e.what() << '\n';
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "quadtune: error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace quadtune
