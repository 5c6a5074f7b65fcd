#pragma once

// The robust problems of docs/model.md sections 10 and 11: `robust:S1+S2+...` tunes the 12 gains of
// `step` for the mean J over the 16 variants of the training set (problems/variants.h) on each of
// the listed scenarios, each variant one flight with its settings applied on top of the
// problem's. A diverged flight counts with its section 7 penalty, so any divergence dominates the
// mean, as intended for training. `robust:step` is the one-scenario case (section 10), and
// `robust:step+climb` the default robust problem (section 11).
//
// QuadrotorTuningProblem flies a robust problem's variants and scenarios as its flights(); the
// batch objective (problems/quadrotor_batch.h) makes one pass of the candidates' lanes per flight,
// and each variant's disturbance tables are built once and shared (problems/flight_conditions.h).

#include <span>
#include <string_view>
#include <vector>

#include "quadtune/problems/model_settings.h"
#include "quadtune/problems/tuning_problem.h"
#include "quadtune/problems/variants.h"

namespace quadtune {

inline constexpr std::string_view kRobustPrefix = "robust:";

// The robust problems that `quadtune list` prints with their reference optima, in its order.
const std::vector<TuningProblemDefinition>& robust_problem_definitions();

// Whether a problem name is of the family robust:S1+S2+... (well formed or not).
bool is_robust_problem_name(std::string_view name);

// The definition of `robust:S1+S2+...`. Throws std::invalid_argument, in one line, for a name
// that lists no scenario, an empty or unknown scenario, or one scenario twice.
TuningProblemDefinition robust_problem_definition(std::string_view name);

// `base` with each variant of `set` applied, in the set's order. Throws std::invalid_argument when
// a variant cannot fly with `base` (say a dt that no control period of 2 ms is a multiple of).
std::vector<ModelSettings> variant_flights(const ModelSettings& base, const VariantSet& set);

// The fitness of a problem from its flights' J: their mean, summed in order (so that the scalar,
// batch and derivative paths agree), and a single flight's J exactly.
double mean_fitness(std::span<const double> flight_fitness);

}  // namespace quadtune
