#include "quadtune/problems/robust_problem.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "quadtune/plant/trajectory.h"
#include "quadtune/problems/fitness.h"
#include "quadtune/util/join.h"

namespace quadtune {
namespace {

std::vector<std::string> split_scenarios(std::string_view name) {
  const std::string problem(name);
  const std::string valid =
      " (robust:S1+S2+..., each S one of " + join_names(scenario_names()) + ")";
  std::string_view rest = name.substr(kRobustPrefix.size());
  if (rest.empty())
    throw std::invalid_argument("problem '" + problem + "' names no scenario" + valid);
  std::vector<std::string> scenarios;
  while (true) {
    const std::size_t plus = rest.find('+');
    const std::string scenario(rest.substr(0, plus));
    if (scenario.empty())
      throw std::invalid_argument("problem '" + problem + "' has an empty scenario" + valid);
    const std::vector<std::string>& known = scenario_names();
    if (std::find(known.begin(), known.end(), scenario) == known.end())
      throw std::invalid_argument("problem '" + problem + "': unknown scenario '" + scenario + "'" +
                                  valid);
    if (std::find(scenarios.begin(), scenarios.end(), scenario) != scenarios.end())
      throw std::invalid_argument("problem '" + problem + "' lists scenario '" + scenario +
                                  "' twice");
    scenarios.push_back(scenario);
    if (plus == std::string_view::npos) return scenarios;
    rest.remove_prefix(plus + 1);
  }
}

}  // namespace

bool is_robust_problem_name(std::string_view name) {
  return name.starts_with(kRobustPrefix);
}

TuningProblemDefinition robust_problem_definition(std::string_view name) {
  if (!is_robust_problem_name(name))
    throw std::invalid_argument("problem '" + std::string(name) + "' is not robust:S1+S2+...");
  std::vector<std::string> scenarios = split_scenarios(name);
  const std::string flights =
      std::to_string(kTrainingVariants) + " variants of the training set" +
      (scenarios.size() > 1 ? " on each of " + join_in_words(scenarios) : "");
  return {std::string(name),
          "12 shared gains on " + join_in_words(scenarios) +
              ", J = the mean of J_x + J_y + J_z + J_psi over the " + flights +
              " (docs/model.md sections 10-11; `quadtune variants " + std::string(name) + "`)",
          GainLayout::kShared12,
          {},
          {std::begin(kJointFitnessLoops), std::end(kJointFitnessLoops)},
          std::move(scenarios),
          &training_set()};
}

const std::vector<TuningProblemDefinition>& robust_problem_definitions() {
  static const std::vector<TuningProblemDefinition> definitions = {
      robust_problem_definition("robust:step"), robust_problem_definition("robust:step+climb")};
  return definitions;
}

std::vector<ModelSettings> variant_flights(const ModelSettings& base, const VariantSet& set) {
  std::vector<ModelSettings> flights;
  flights.reserve(set.variants.size());
  for (const Variant& v : set.variants) flights.push_back(apply_variant(base, v));
  return flights;
}

double mean_fitness(std::span<const double> flight_fitness) {
  double sum = 0.0;
  for (double j : flight_fitness) sum += j;
  return sum / static_cast<double>(flight_fitness.size());
}

}  // namespace quadtune
