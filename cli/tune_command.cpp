// `quadtune tune --optimizer O --problem P --budget N --seed S [--json]` (docs/cli.md):
// one run, printed as the result record of section 6.

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "quadtune/campaign/campaign_config.h"
#include "quadtune/campaign/tuning_run.h"
#include "quadtune/cli/assignments.h"
#include "quadtune/cli/command.h"
#include "quadtune/optimizers/observers.h"
#include "quadtune/optimizers/test_functions.h"
#include "quadtune/problems/problem_registry.h"

namespace quadtune::cli {
namespace {

struct TuneOptions {
  std::string optimizer;
  std::string problem = "step";
  std::string budget = "1000";
  std::string seed = "1";
  std::vector<std::string> options;
  std::vector<std::string> settings;
  bool json = false;
};

template <class Integer>
Integer parse_integer(const std::string& what, const std::string& text, Integer minimum) {
  Integer value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || text[0] == '-' || error != std::errc() || end != text.data() + text.size() ||
      value < minimum)
    throw UsageError(what + " must be an integer of at least " + std::to_string(minimum) +
                     ", got '" + text + "'");
  return value;
}

// Throws UsageError for a `--set` that the problem would ignore: every setting on a test
// function, and on a robust problem each setting that all of its variants draw for themselves.
void refuse_unused_settings(const std::string& problem, const std::vector<std::string>& settings) {
  if (settings.empty()) return;
  const std::string first(assignment_name(settings.front()));
  if (is_test_function_name(problem))
    throw UsageError("--set " + first + ": problem " + problem +
                     " is a test function, which uses no model setting");
  std::optional<TuningProblemDefinition> definition;
  try {
    definition = quadrotor_problem_definition(problem);
  } catch (const std::invalid_argument&) {
    return;  // an unknown problem: run_tuning names the valid ones
  }
  if (!definition->variants || definition->variants->variants.empty()) return;
  for (const std::string& assignment : settings) {
    const std::string_view name = assignment_name(assignment);
    bool drawn = true;
    for (const Variant& v : definition->variants->variants)
      drawn = drawn && std::any_of(v.assignments.begin(), v.assignments.end(),
                                   [&](const auto& a) { return a.first == name; });
    if (drawn)
      throw UsageError("--set " + std::string(name) + ": problem " + problem +
                       " would ignore it, since each of its variants sets " + std::string(name) +
                       " itself (see quadtune variants " + problem + ")");
  }
}

int run_tune(const TuneOptions& options, const OptimizerRegistry& registry) {
  const auto budget = parse_integer<std::size_t>("--budget", options.budget, 1);
  if (budget > kMaxBudget)
    throw UsageError("--budget must be at most " + std::to_string(kMaxBudget) + ", got '" +
                     options.budget + "'");
  const auto seed = parse_integer<std::uint64_t>("--seed", options.seed, 0);

  refuse_repeated_names(options.options, "--option");
  std::vector<OptionAssignment> assignments;
  for (const std::string& text : options.options) {
    const QualifiedOption o = parse_qualified_option(text);
    if (o.optimizer != options.optimizer)
      throw UsageError("option '" + text + "' is for " + o.optimizer + ", not " +
                       options.optimizer);
    assignments.emplace_back(o.key, o.value);
  }
  const Optimizer optimizer = registry.make(options.optimizer, assignments);

  const ModelSettings settings = settings_of(options.settings);
  refuse_unused_settings(options.problem, options.settings);
  ProgressBar progress;
  const TuningRun run = run_tuning(optimizer, options.problem, settings, budget, seed, {&progress});
  const Summary& summary = run.summary;
  const RecordExtras& extras = run.extras;

  if (options.json) {
    fmt::print("{}\n", result_record(summary, extras).dump());
    return 0;
  }
  fmt::print("{} on {}: best f = {:.6g} after {} evaluations ({}, {:.2f} s)\n", summary.optimizer,
             summary.problem, summary.best_f, summary.evaluations,
             termination_name(summary.termination), summary.wall_seconds);
  fmt::print("best x = [{:.6g}]\n", fmt::join(summary.best_x, ", "));
  for (const auto& [scenario, j] : extras.generalisation)
    fmt::print("  on {:<8} J = {:.6g}{}\n", scenario, j,
               j >= settings.divergence_penalty ? " (diverged)" : "");
  auto print_held_out = [](const char* indent, const nlohmann::ordered_json& h) {
    fmt::print("{}held out: {} of {} test flights diverged, survivors' mean J = {}\n", indent,
               h["failures"].get<std::size_t>(), h["flights"].get<std::size_t>(),
               h["mean_J"].is_null() ? "none" : fmt::format("{:.6g}", h["mean_J"].get<double>()));
  };
  const nlohmann::ordered_json& mo = extras.multi_objective;
  if (mo.is_null()) {
    if (!extras.held_out.is_null()) print_held_out("  ", extras.held_out);
    return 0;
  }
  fmt::print("front: {} non-dominated points, hypervolume {}\n", mo["front"].size(),
             mo["hypervolume"].is_null() ? "not measured (no reference)"
                                         : fmt::format("{:.6g}", mo["hypervolume"].get<double>()));
  for (const auto& [name, point] : mo["points"].items()) {
    std::vector<std::string> f;
    for (const auto& v : point["f"])
      f.push_back(v.is_null() ? "inf" : fmt::format("{:.6g}", v.get<double>()));
    fmt::print("  {:<12} ({})\n", name, fmt::join(f, ", "));
    if (point.contains("held_out")) print_held_out("    ", point["held_out"]);
  }
  return 0;
}

}  // namespace

void add_tune_command(CLI::App& app, CommandAction& action, const OptimizerRegistry& registry) {
  auto options = std::make_shared<TuneOptions>();
  CLI::App* tune =
      app.add_subcommand("tune", "Run one optimizer on one problem and print the result");
  tune->add_option("--optimizer", options->optimizer, "Optimizer name (see `quadtune list`)")
      ->required();
  tune->add_option("--problem", options->problem,
                   "Problem name: step, step18, loop:..., robust:S1+S2+... (robust:step, "
                   "robust:step+climb), sphere:N, rosenbrock:N, rastrigin:N, ackley:N, "
                   "ellipsoid:N, ellipsoid_rotated:N; multi-objective: mo:P for any of the "
                   "quadrotor problems P, zdt1:N, zdt2:N (see `quadtune list`)")
      ->capture_default_str();
  tune->add_option("--budget", options->budget, "Objective evaluations allowed (at least 1)")
      ->capture_default_str();
  tune->add_option("--seed", options->seed, "Seed of the run's generator (a non-negative integer)")
      ->capture_default_str();
  tune->add_option("--option", options->options,
                   "Optimizer option as name.key=value, repeatable, each key once (see `quadtune "
                   "list`)");
  tune->add_option("--set", options->settings,
                   "Model setting name=value, repeatable, each name once; one the problem uses "
                   "(none on a test function, none that a robust problem's variants set)");
  tune->add_flag("--json", options->json, "Print the result record (docs/cli.md) as JSON");
  tune->callback([&action, &registry, options] {
    action = [options, &registry] { return run_tune(*options, registry); };
  });
}

}  // namespace quadtune::cli
