// The options and the problem check of `ceres` and `ceres-autodiff` (optimizers/ceres_optimizer.h):
// no Ceres call, so that the quadtune tool validates and lists them without loading its Ceres
// module (cli/backend_modules.h).

#include <climits>
#include <string>

#include "quadtune/optimizers/ceres_optimizer.h"
#include "quadtune/optimizers/problem.h"

namespace quadtune {

std::string CeresOptions::validate() const {
  if (max_iterations < 1 || max_iterations > static_cast<std::size_t>(INT_MAX))
    return "max_iterations must be at least 1";
  if (!(function_tolerance >= 0.0) || !(gradient_tolerance >= 0.0) || !(parameter_tolerance >= 0.0))
    return "function_tolerance, gradient_tolerance and parameter_tolerance must be non-negative";
  if (!(numeric_relative_step > 0.0 && numeric_relative_step <= 0.1))
    return "numeric_relative_step must lie in (0, 0.1]";
  if (!(initial_trust_region_radius >= 1e-30 && initial_trust_region_radius <= 1e16))
    return "initial_trust_region_radius must lie in [1e-30, 1e16]";
  return "";
}

std::string check_ceres(const Problem& problem, CeresDerivatives derivatives) {
  if (!problem.has_residuals())
    return "needs a problem with residuals (a least-squares form); " + problem.name + " has none";
  if (derivatives == CeresDerivatives::kExact && !problem.has_residual_jacobian())
    return "needs a problem with an exact residual Jacobian; " + problem.name +
           " has none (use ceres, with central differences)";
  if (problem.residual_count > static_cast<std::size_t>(INT_MAX) ||
      problem.dimension() > static_cast<std::size_t>(INT_MAX))
    return "problem " + problem.name + " is too large for Ceres";
  return "";
}

}  // namespace quadtune
