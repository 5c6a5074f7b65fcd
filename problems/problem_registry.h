#pragma once

// The named quadrotor tuning problems: `step`, `step18` and the per-loop problems of docs/model.md
// section 7, and the robust problems `robust:S1+S2+...` of sections 10 and 11.

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "quadtune/optimizers/problem.h"
#include "quadtune/problems/tuning_problem.h"

namespace quadtune {

// The quadrotor problems that `quadtune list` names, in its order: every one but the robust
// problems over other scenario lists, which quadrotor_problem_definition() makes on demand.
const std::vector<TuningProblemDefinition>& quadrotor_problem_definitions();

// The definition of the quadrotor problem of that name (a listed one or any robust:S1+S2+...);
// throws std::invalid_argument, in one line naming the valid ones, if there is none.
TuningProblemDefinition quadrotor_problem_definition(std::string_view name);

// The problem of that name; throws std::invalid_argument, naming the valid ones, if unknown.
QuadrotorTuningProblem make_quadrotor_problem(std::string_view name,
                                              const ModelSettings& settings = {});

// A quadrotor problem as the generic Problem that optimizers see. The problem is shared, so
// copies of the returned Problem stay valid.
Problem as_generic_problem(std::shared_ptr<const QuadrotorTuningProblem> problem);

// A named problem as optimizers see it, and for a quadrotor problem the problem itself (null for
// a test function), for what a result record adds: full gains, generalisation, held-out test.
struct NamedProblem {
  Problem problem;
  std::shared_ptr<const QuadrotorTuningProblem> quadrotor;
};
NamedProblem make_named_problem(std::string_view name, const ModelSettings& settings = {});

// Any named problem: a quadrotor problem or a test function such as `sphere:10`. Throws
// std::invalid_argument, naming the valid problems, for an unknown name.
Problem make_problem(std::string_view name, const ModelSettings& settings = {});

// The held-out scenarios on which tuned gains are checked (docs/model.md section 6).
inline const std::vector<std::string> kGeneralisationScenarios = {"figure8", "helix", "square"};

// J = J_x + J_y + J_z + J_psi of the problem's gains x (completed with the paper's) on each
// scenario; a diverged run scores the finite penalty.
std::vector<std::pair<std::string, double>> generalisation(
    const QuadrotorTuningProblem& problem, std::span<const double> x,
    const std::vector<std::string>& scenarios = kGeneralisationScenarios);

}  // namespace quadtune
