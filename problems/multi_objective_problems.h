#pragma once

// The engineer's trade-off as a bi-objective problem: `mo:P` for any quadrotor problem P (`step`,
// `step18`, `loop:...`, `robust:S1+S2+...`) minimises (J, effort) over P's gains:
//
//   J       P's fitness (docs/model.md section 7; for a robust problem the mean over its flights, a
//           diverged flight with its penalty), with no effort term (effort_weight must be 0);
//   effort  docs/model.md section 9.6's rotor effort, the RMS over samples and rotors of (W_i -
//   W_h) / W_h,
//           averaged over the same flights as J (a diverged flight's over its samples before the
//           failure).
//
// Both come from the same flights in one pass: on the scalar path (each flight alone, a robust
// problem's variants side by side) and on the batch path (points side by side in SIMD lanes),
// with the same numbers, bit for bit. A flight that P flies in the idealised loop flies the flight
// loop here, which gives the same J bit for bit and measures the effort. The hypervolume frame is
// P's entry of configs/mo_reference.json, or the rule for a problem it does not list
// (problems/mo_reference.h).

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "quadtune/optimizers/multi_objective_problem.h"
#include "quadtune/problems/model_settings.h"
#include "quadtune/problems/multi_objective_names.h"
#include "quadtune/problems/tuning_problem.h"

namespace quadtune {

// The objectives' names, in order.
inline const std::vector<std::string> kTradeoffObjectives = {"J", "effort"};

// (J, effort) at x into f, on the scalar path.
void tradeoff_objectives(const QuadrotorTuningProblem& problem, std::span<const double> x,
                         std::span<double> f);
// (J, effort) of every point into values (point after point), on the batch path.
void tradeoff_objectives_batch(const QuadrotorTuningProblem& problem, const PointSet& points,
                               std::span<double> values);

// P of `mo:P`; throws std::invalid_argument, in one line, when the name has no quadrotor problem
// after the prefix.
std::string tradeoff_base_problem(std::string_view name);

// P's problem under `settings`; throws std::invalid_argument for a bad name (as
// tradeoff_base_problem), a problem P that is unknown or not a quadrotor problem, bad settings, or
// an effort_weight other than 0.
QuadrotorTuningProblem make_tradeoff_quadrotor_problem(std::string_view name,
                                                       const ModelSettings& settings = {});

// `problem` as the MultiObjectiveProblem `name` (its hypervolume frame as above). The problem is
// shared, so copies of the returned one stay valid.
MultiObjectiveProblem as_tradeoff_problem(std::shared_ptr<const QuadrotorTuningProblem> problem,
                                          std::string name);

// Any multi-objective problem by name: `mo:P` or a test function such as zdt1:10. Throws
// std::invalid_argument, in one line naming the valid ones, for any other name.
MultiObjectiveProblem make_multi_objective_problem(std::string_view name,
                                                   const ModelSettings& settings = {});

}  // namespace quadtune
