#pragma once

// Exact derivatives of the quadrotor problems by forward-mode automatic differentiation: the same
// templated simulation run on ceres::Jet, one dual part per tuned gain (docs/design.md
// section 5.6). Only built with Ceres (QUADTUNE_WITH_CERES).

#include <span>

#include "quadtune/problems/tuning_problem.h"

namespace quadtune {

// The residuals, their Jacobian (row-major, residual_count() x dimension()) and J at x. Returns
// false for a diverged run.
bool quadrotor_residual_jacobian(const QuadrotorTuningProblem& problem, std::span<const double> x,
                                 std::span<double> residuals, std::span<double> jacobian,
                                 double& objective);

// J at x and its gradient. A diverged run's penalty is flat in the gains: its gradient is zero.
double quadrotor_gradient(const QuadrotorTuningProblem& problem, std::span<const double> x,
                          std::span<double> gradient);

}  // namespace quadtune
