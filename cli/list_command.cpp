// `quadtune list [--markdown]`: the optimizers with their options, the problems, the scenarios and
// the model settings, one line each, or with --markdown as the Markdown tables that docs/ holds
// between marker comments (tests/docs/list_markdown.cmake fails when the two differ).

#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "quadtune/cli/command.h"
#include "quadtune/optimizers/mo_test_functions.h"
#include "quadtune/optimizers/test_functions.h"
#include "quadtune/plant/trajectory.h"
#include "quadtune/problems/mo_reference.h"
#include "quadtune/problems/model_settings.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/reports/format.h"
#include "quadtune/reports/reference_optima.h"

namespace quadtune::cli {
namespace {

// f_ref from configs/reference_optima.json, or nothing when it lists none.
std::string reference_value(const std::string& problem) {
  const auto reference = reports::ReferenceOptima::builtin().find(problem);
  return reference ? reports::format_number(reference->f_ref, 10) : std::string();
}

struct ProblemRow {
  std::string name, dimension, description, f_ref;
  bool multi_objective = false;  // no f_ref: a hypervolume frame (configs/mo_reference.json)
};

// Every problem, in the order both listings print them: the quadrotor problems, then the test
// function families.
std::vector<ProblemRow> problem_rows() {
  std::vector<ProblemRow> rows;
  for (const TuningProblemDefinition& d : quadrotor_problem_definitions()) {
    const std::size_t dimension = d.tuned_gains.empty()
                                      ? static_cast<std::size_t>(gain_count(d.layout))
                                      : d.tuned_gains.size();
    rows.push_back({d.name, std::to_string(dimension), d.description, reference_value(d.name)});
  }
  rows.push_back({"robust:S1+S2+...", "12",
                  "the robust problem over any scenarios: the mean J over the 16 training variants "
                  "on each listed scenario (docs/model.md section 11)",
                  ""});
  for (const std::string& family : test_function_families())
    rows.push_back(
        {family + ":N", "N", test_function_description(family), reference_value(family + ":1")});
  std::string listed;
  for (const MultiObjectiveReferenceEntry& e : MultiObjectiveReferences::builtin().entries())
    listed += (listed.empty() ? "" : ", ") + e.problem;
  rows.push_back(
      {"mo:P", "P's",
       "multi-objective: (J, effort) over the gains of any quadrotor problem P above, "
       "the effort the mean over the same flights as J (docs/model.md section 9.6); hypervolume "
       "frames and reference fronts in configs/mo_reference.json" +
           (listed.empty() ? std::string() : " (" + listed + ")"),
       "", true});
  for (const std::string& family : mo_test_function_families())
    rows.push_back(
        {family + ":N", "N", "multi-objective: " + mo_test_function_description(family), "", true});
  return rows;
}

// The description, with the kind of problem it solves where that is not single-objective alone.
std::string described(const OptimizerInfo& info) {
  if (!info.multi_objective) return info.description;
  return info.description + " [" + objective_kind(info) + "]";
}

std::string option_list(const OptimizerInfo& info) {
  std::string options;
  for (const OptionDoc& o : info.options)
    options += (options.empty() ? "" : " ") + o.key + "=" + o.default_value;
  return options;
}

int print_text(const OptimizerRegistry& registry) {
  const nlohmann::json values = to_json(ModelSettings{});
  fmt::print("optimizers (--option name.key=value):\n");
  auto print_info = [](const OptimizerInfo& info, const char* indent) {
    const std::string options = option_list(info);
    fmt::print("{}{:<15} {}{}\n", indent, info.name, described(info),
               options.empty() ? "" : "; " + options);
  };
  for (const OptimizerInfo& info : registry.list()) {
    print_info(info, "  ");
    for (const OptimizerInfo& member : info.members) print_info(member, "    ");
  }
  fmt::print("problems:\n");
  for (const ProblemRow& row : problem_rows())
    fmt::print("  {:<18} {:>2} gains  {}{}\n", row.name, row.dimension, row.description,
               row.multi_objective ? ""
               : row.f_ref.empty() ? "; f_ref not known"
                                   : "; f_ref = " + row.f_ref);
  fmt::print("scenarios:\n");
  for (const std::string& name : scenario_names())
    fmt::print("  {:<15} {}\n", name, scenario_description(name));
  fmt::print("settings (--set name=value):\n");
  for (const SettingInfo& s : setting_infos())
    fmt::print("  {:<22} = {:<20} {}\n", s.name, values[s.name].dump(), s.description);
  return 0;
}

// Text for a Markdown table cell: '|' escaped everywhere (GitHub's tables split on it even inside
// code spans), and outside code spans '<' and '>' as entities, so that "<ALGORITHM>" is not taken
// for HTML.
std::string cell(const std::string& text) {
  std::string out;
  bool in_code = false;
  for (const char c : text) {
    if (c == '`') in_code = !in_code;
    if (c == '|')
      out += "\\|";
    else if (!in_code && c == '<')
      out += "&lt;";
    else if (!in_code && c == '>')
      out += "&gt;";
    else
      out += c;
  }
  return out;
}

std::string code(const std::string& text) {
  return cell("`" + text + "`");
}

// One table between the marker comments that docs/ keeps it between.
void print_block(const char* name, const std::string& header,
                 const std::vector<std::string>& rows) {
  fmt::print("<!-- BEGIN quadtune list --markdown: {} -->\n{}\n", name, header);
  for (const std::string& row : rows) fmt::print("{}\n", row);
  fmt::print("<!-- END quadtune list --markdown: {} -->\n", name);
}

int print_markdown(const OptimizerRegistry& registry) {
  std::vector<std::string> optimizers;
  auto add_optimizer = [&](const OptimizerInfo& info) {
    std::string options;
    for (const OptionDoc& o : info.options)
      options += (options.empty() ? "" : " ") + code(o.key + "=" + o.default_value);
    if (options.empty()) options = info.members.empty() ? "none" : "each member's, below";
    optimizers.push_back("| " + code(info.name) + " | " + cell(described(info)) + " | " + options +
                         " |");
  };
  for (const OptimizerInfo& info : registry.list()) {
    add_optimizer(info);
    for (const OptimizerInfo& member : info.members) add_optimizer(member);
  }
  print_block("optimizers", "| name | what | options (defaults) |\n|---|---|---|", optimizers);

  std::vector<std::string> problems;
  for (const ProblemRow& row : problem_rows())
    problems.push_back("| " + code(row.name) + " | " + row.dimension + " | " +
                       cell(row.description) + " | " +
                       (row.multi_objective ? "none (multi-objective)"
                        : row.f_ref.empty() ? "not known"
                                            : row.f_ref) +
                       " |");
  fmt::print("\n");
  print_block("problems", "| name | gains | what | f_ref |\n|---|---|---|---|", problems);

  std::vector<std::string> scenarios;
  for (const std::string& name : scenario_names())
    scenarios.push_back("| " + code(name) + " | " + cell(scenario_description(name)) + " |");
  fmt::print("\n");
  print_block("scenarios", "| name | what |\n|---|---|", scenarios);

  const nlohmann::json values = to_json(ModelSettings{});
  std::vector<std::string> settings;
  for (const SettingInfo& s : setting_infos())
    settings.push_back("| " + code(s.name) + " | " + code(values[s.name].dump()) + " | " +
                       cell(s.description) + " |");
  fmt::print("\n");
  print_block("settings", "| setting | default | meaning |\n|---|---|---|", settings);
  return 0;
}

}  // namespace

void add_list_command(CLI::App& app, CommandAction& action, const OptimizerRegistry& registry) {
  CLI::App* list = app.add_subcommand(
      "list", "List the optimizers and their options, the problems, scenarios and model settings");
  auto markdown = std::make_shared<bool>(false);
  list->add_flag("--markdown", *markdown,
                 "Print the optimizers, problems, scenarios and settings as the Markdown tables of "
                 "docs/optimizers.md and docs/problems.md")
      ->multi_option_policy(CLI::MultiOptionPolicy::Throw);
  list->callback([&action, &registry, markdown] {
    action = [&registry, markdown] {
      return *markdown ? print_markdown(registry) : print_text(registry);
    };
  });
}

}  // namespace quadtune::cli
