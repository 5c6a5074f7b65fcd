#pragma once

// The robust problems of MODEL.md section 10: `robust:step` tunes the 12 gains of `step` for the
// mean J over the 16 variants of the training set (problems/variants.h), each variant one flight of
// `step` with its settings applied on top of the problem's. A diverged variant counts with its
// section 7 penalty, so any divergence dominates the mean, as intended for training.
//
// QuadrotorTuningProblem flies a robust problem's variants as its flights(); the batch objective
// (problems/quadrotor_batch.h) makes one pass of the candidates' lanes per variant, and each
// variant's disturbance tables are built once and shared (problems/flight_conditions.h).

#include <span>
#include <vector>

#include "problems/model_settings.h"
#include "problems/tuning_problem.h"
#include "problems/variants.h"

namespace quadtune {

// The robust problems, in the order `quadtune list` prints them.
const std::vector<TuningProblemDefinition>& robust_problem_definitions();

// `base` with each variant of `set` applied, in the set's order. Throws std::invalid_argument when
// a variant cannot fly with `base` (say a dt that no control period of 2 ms is a multiple of).
std::vector<ModelSettings> variant_flights(const ModelSettings& base, const VariantSet& set);

// The fitness of a problem from its flights' J: their mean, summed in order (so that the scalar,
// batch and derivative paths agree), and a single flight's J exactly.
double mean_fitness(std::span<const double> flight_fitness);

}  // namespace quadtune
