#pragma once

// Data profiles (Moré & Wild, "Benchmarking derivative-free optimization algorithms", SIAM J.
// Optim. 20(1), 2009, section 2) and performance profiles (Dolan & Moré, "Benchmarking
// optimization software with performance profiles", Math. Program. 91, 2002) of runs given as
// best-so-far histories.
//
// A problem p is passed by solver s after t_{p,s} evaluations, the first at which the convergence
// test (Moré & Wild eq. 2.2)
//     f(x0) - f(x) >= (1 - tau) (f(x0) - f_L)
// holds, with x0 the run's first point, f(x) its best-so-far value and f_L the best value any
// solver found on p; t_{p,s} = infinity if it never holds within the run.
//   data profile         d_s(alpha) = |{p : t_{p,s} / (n_p + 1) <= alpha}| / |P|   (eq. 2.3)
//   performance profile  rho_s(r)   = |{p : t_{p,s} / min_s' t_{p,s'} <= r}| / |P|  (Dolan-Moré)
// alpha counts simplex gradients (n_p + 1 evaluations); a failure never counts, at any alpha or r.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "quadtune/reports/runtime_profiles.h"

namespace quadtune::reports {

// The tolerances of the report's profiles, tau = 10^-1, 10^-3, 10^-5 (Moré & Wild's choice).
inline constexpr double kProfileTolerances[] = {1e-1, 1e-3, 1e-5};

// One problem of the profile: its dimension and one run per solver (nullopt where the solver has
// no run on it, which counts as a failure).
struct ProfileProblem {
  std::string name;
  std::size_t dimension = 0;
  std::vector<std::optional<RunHistory>> runs;  // one per solver, in the solvers' order
};

// f(x0) of a run: the value of its first recorded point (evaluation 1, or the first finite value
// where the first evaluations had none); nullopt for a run without one.
std::optional<double> first_value(const RunHistory& run);

// t: the evaluations after which the run first passes the convergence test with f_L and tau.
std::optional<double> evaluations_to_converge(const RunHistory& run, double f_L, double tau);

// t_{p,s} for every problem p and solver s at one tolerance.
struct ConvergenceTimes {
  double tau = 0.0;
  std::vector<std::size_t> dimensions;                    // n_p
  std::vector<std::vector<std::optional<double>>> times;  // [p][s]
};
ConvergenceTimes convergence_times(const std::vector<ProfileProblem>& problems, double tau);

// The profiles of solver s as steps: fraction of problems passed at x and beyond, one point per
// distinct x, ascending (x = alpha for the data profile, the ratio r for the performance profile).
std::vector<EcdfPoint> data_profile(const ConvergenceTimes& times, std::size_t solver);
std::vector<EcdfPoint> performance_profile(const ConvergenceTimes& times, std::size_t solver);

// The same profiles' values at one x.
double data_profile_at(const ConvergenceTimes& times, std::size_t solver, double alpha);
double performance_profile_at(const ConvergenceTimes& times, std::size_t solver, double ratio);

}  // namespace quadtune::reports
