// `quadtune variants PROBLEM [--test] [--json]`: the variants of a robust problem's training set
// (or, with --test, of the held-out test set), each with every setting it changes, as `--set`
// arguments that fly it alone with `quadtune simulate` (docs/model.md section 10).

#include <fmt/core.h>

#include <memory>
#include <string>

#include "quadtune/cli/command.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/problems/robust_problem.h"
#include "quadtune/problems/variants.h"

namespace quadtune::cli {
namespace {

struct VariantsOptions {
  std::string problem;
  bool test = false;
  bool json = false;
};

TuningProblemDefinition quadrotor_definition(const std::string& name) {
  try {
    return quadrotor_problem_definition(name);
  } catch (const std::invalid_argument& e) {
    if (is_robust_problem_name(name)) throw UsageError(e.what());
  }
  throw UsageError("unknown problem '" + name +
                   "' (valid: robust:S1+S2+..., such as robust:step or robust:step+climb; with "
                   "--test any quadrotor problem)");
}

// The training set of a robust problem; the test set, which every quadrotor problem's held-out
// check flies, with --test.
const VariantSet& chosen_set(const VariantsOptions& options) {
  const TuningProblemDefinition d = quadrotor_definition(options.problem);
  if (options.test) return test_set();
  if (!d.variants)
    throw UsageError("problem '" + d.name +
                     "' has no training variants (it flies its settings alone); its held-out "
                     "test set: quadtune variants " +
                     d.name + " --test");
  return *d.variants;
}

int run_variants(const VariantsOptions& options) {
  const VariantSet& set = chosen_set(options);
  const char* role = options.test ? "test" : "training";
  if (options.json) {
    nlohmann::ordered_json variants = nlohmann::ordered_json::array();
    for (const Variant& v : set.variants) {
      nlohmann::ordered_json settings = nlohmann::ordered_json::object();
      for (const auto& [name, value] : v.assignments) settings[name] = value;
      variants.push_back({{"index", v.index}, {"settings", settings}});
    }
    const nlohmann::ordered_json out = {
        {"problem", options.problem},       {"set", role},
        {"distribution", set.distribution}, {"set_seed", set.set_seed},
        {"count", set.variants.size()},     {"variants", variants}};
    fmt::print("{}\n", out.dump());
    return 0;
  }
  fmt::print(
      "{}: {} set, {} variants of the distribution {} (docs/model.md section 10), set seed {}\n",
      options.problem, role, set.variants.size(), set.distribution, set.set_seed);
  fmt::print("fly one alone: quadtune simulate --scenario S --gains G followed by its line\n");
  for (const Variant& v : set.variants) {
    std::string line;
    for (const auto& [name, value] : v.assignments)
      line += (line.empty() ? "--set " : " --set ") + name + "=" + value;
    fmt::print("{:>2}  {}\n", v.index, line);
  }
  return 0;
}

}  // namespace

void add_variants_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<VariantsOptions>();
  CLI::App* variants = app.add_subcommand(
      "variants",
      "Print the variants of a robust problem's training set (or of the test set), each with "
      "the --set arguments that fly it alone");
  variants->add_option("problem", options->problem, "A robust problem, such as robust:step")
      ->required();
  variants->add_flag("--test", options->test,
                     "The held-out test set (32 variants, set seed 2) instead of the training set");
  variants->add_flag("--json", options->json,
                     "Print one JSON object: problem, set, distribution, set_seed, count, "
                     "variants[{index, settings{name: value text}}]");
  variants->callback([&action, options] { action = [options] { return run_variants(*options); }; });
}

}  // namespace quadtune::cli
