#include "problems/robust_problem.h"

#include "problems/fitness.h"

namespace quadtune {

const std::vector<TuningProblemDefinition>& robust_problem_definitions() {
  const std::vector<int> joint(std::begin(kJointFitnessLoops), std::end(kJointFitnessLoops));
  static const std::vector<TuningProblemDefinition> definitions = {
      {"robust:step",
       "12 shared gains on step, J = the mean of J_x + J_y + J_z + J_psi over the 16 variants of "
       "the training set (MODEL.md section 10; `quadtune variants robust:step`)",
       GainLayout::kShared12,
       {},
       joint,
       "step",
       &training_set()},
  };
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
