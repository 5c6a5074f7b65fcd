#pragma once

// The named quadrotor tuning problems: `step`, `step18` and the per-loop problems of MODEL.md
// section 7.

#include <string>
#include <string_view>
#include <vector>

#include "benchmarks/tuning_problem.h"

namespace quadtune {

// Every quadrotor problem, in the order `quadtune list` prints them.
const std::vector<TuningProblemDefinition>& quadrotor_problem_definitions();

// The problem of that name; throws std::invalid_argument, naming the valid ones, if unknown.
QuadrotorTuningProblem make_quadrotor_problem(std::string_view name,
                                              const ModelSettings& settings = {});

}  // namespace quadtune
