// `quadtune list`: the optimizers with their options, the problems, the scenarios and the model
// settings, one line each.

#include <fmt/core.h>

#include "cli/command.h"
#include "optimizers/test_functions.h"
#include "plant/trajectory.h"
#include "problems/model_settings.h"
#include "problems/problem_registry.h"
#include "reports/format.h"
#include "reports/reference_optima.h"

namespace quadtune::cli {
namespace {

// "f_ref = 0.1234" from configs/reference_optima.json, or a note that it lists none.
std::string reference_text(const std::string& problem) {
  const auto reference = reports::ReferenceOptima::builtin().find(problem);
  return reference ? "f_ref = " + reports::format_number(reference->f_ref, 10)
                   : std::string("f_ref not known");
}

int run_list(const OptimizerRegistry& registry) {
  const ModelSettings defaults;
  const nlohmann::json values = to_json(defaults);
  fmt::print("optimizers (--option name.key=value):\n");
  auto print_info = [](const OptimizerInfo& info, const char* indent) {
    std::string options;
    for (const OptionDoc& o : info.options)
      options += (options.empty() ? "" : " ") + o.key + "=" + o.default_value;
    fmt::print("{}{:<15} {}{}\n", indent, info.name, info.description,
               options.empty() ? "" : "; " + options);
  };
  for (const OptimizerInfo& info : registry.list()) {
    print_info(info, "  ");
    for (const OptimizerInfo& member : info.members) print_info(member, "    ");
  }
  fmt::print("problems:\n");
  for (const TuningProblemDefinition& d : quadrotor_problem_definitions()) {
    const std::size_t dimension = d.tuned_gains.empty()
                                      ? static_cast<std::size_t>(gain_count(d.layout))
                                      : d.tuned_gains.size();
    fmt::print("  {:<18} {:>2} gains  {}; {}\n", d.name, dimension, d.description,
               reference_text(d.name));
  }
  fmt::print("  {:<18} 12 gains  {}\n", "robust:S1+S2+...",
             "the robust problem over any scenarios: the mean J over the 16 training variants on "
             "each listed scenario (MODEL.md section 11); f_ref for those listed above");
  for (const std::string& family : test_function_families())
    fmt::print("  {:<18}  N gains  {}; {}\n", family + ":N", test_function_description(family),
               reference_text(family + ":1"));
  fmt::print("scenarios:\n");
  for (const std::string& name : scenario_names())
    fmt::print("  {:<15} {}\n", name, scenario_description(name));
  fmt::print("settings (--set name=value):\n");
  for (const SettingInfo& s : setting_infos())
    fmt::print("  {:<22} = {:<20} {}\n", s.name, values[s.name].dump(), s.description);
  return 0;
}

}  // namespace

void add_list_command(CLI::App& app, CommandAction& action, const OptimizerRegistry& registry) {
  CLI::App* list = app.add_subcommand(
      "list", "List the optimizers and their options, the problems, scenarios and model settings");
  list->callback([&action, &registry] { action = [&registry] { return run_list(registry); }; });
}

}  // namespace quadtune::cli
