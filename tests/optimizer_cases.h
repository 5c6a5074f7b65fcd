#pragma once

// Every registered optimizer's entry in the standard suite (tests/test_optimizer_suite.cpp).
// Adding an optimizer takes one entry here: its convergence thresholds on sphere:10 and
// rosenbrock:5 at a stated budget (a median over seeds must fall below them), and option
// assignments that its validation must reject. An optimizer that refuses some problems
// (Optimizer::check, e.g. least squares on a problem without residuals) runs the suite's other
// tests on the problems it accepts; it must accept sphere and rosenbrock.

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "quadtune/optimizers/registry.h"

namespace quadtune::testing {

struct OptimizerCase {
  std::string name;
  std::size_t sphere_budget;
  double sphere_threshold;  // median best f on sphere:10 over seeds 1..5
  std::size_t rosenbrock_budget;
  double rosenbrock_threshold;  // median best f on rosenbrock:5 over seeds 1..5
  std::vector<std::vector<OptionAssignment>> invalid_options;
  // A run that ends as budget exhausted spent its whole budget, or left at most this many
  // evaluations per dimension unspent (a step it could not pay for in full, e.g. a Jacobian by
  // differences).
  std::size_t unspent_per_dimension = 0;
};

// gtest names a case by this, instead of printing its bytes.
inline void PrintTo(const OptimizerCase& c, std::ostream* os) {
  *os << c.name;
}

#ifdef QUADTUNE_HAVE_NLOPT
inline std::vector<std::vector<OptionAssignment>> nlopt_invalid_options() {
  return {{{"start", "middle"}},     {{"start", ""}},         {{"initial_step", "-1"}},
          {{"initial_step", "0.6"}}, {{"restarts", "maybe"}}, {{"xtol_rel", "-1"}},
          {{"ftol_rel", "-1e-3"}},   {{"population", "1"}},   {{"population", "-3"}},
          {{"population", "many"}}};
}
#endif

#ifdef QUADTUNE_HAVE_PAGMO
// Options every pagmo:<algorithm> member refuses, with its own (a parameter of another member
// is an unknown option).
inline std::vector<std::vector<OptionAssignment>> pagmo_invalid_options(
    std::vector<std::vector<OptionAssignment>> own) {
  for (auto&& common : std::vector<std::vector<OptionAssignment>>{{{"population", "1000001"}},
                                                                  {{"population", "-2"}},
                                                                  {{"restarts", "maybe"}},
                                                                  {{"batch", "2"}},
                                                                  {{"limit_of_nothing", "1"}}})
    own.push_back(common);
  return own;
}
#endif

inline const std::vector<OptimizerCase>& optimizer_cases() {
  static const std::vector<OptimizerCase> cases = {
      // The floor: a uniform sample's expected sphere:10 value is 87, its best of 5,000 about 14.
      {"random", 5000, 25.0, 5000, 1500.0, {{{"batch_size", "0"}}, {{"batch_size", "-3"}}}},
      // Measured medians over seeds 1-5 at 5,000 evaluations: sphere:10 7.5e-8, rosenbrock:5 0.52
      // (seeds 1-20: 4e-8 and 0.74; about 30% of Rosenbrock runs end between 2.8 and 7.2).
      {"pso",
       5000,
       2e-7,
       5000,
       1.5,
       {{{"population", "1"}},
        {{"population", "0"}},
        {{"inertia", "-0.1"}},
        {{"inertia", "1"}},
        {{"c1", "-1"}},
        {{"c2", "-0.5"}},
        {{"topology", "star"}},
        {{"topology", ""}},
        {{"velocity_clamp", "0"}},
        {{"velocity_clamp", "-0.5"}},
        {{"velocity_clamp", "1.5"}}}},
      // Measured medians over seeds 1-5 at 5,000 evaluations, with the paper's settings: sphere:10
      // 1.6e-4, rosenbrock:5 1.65. The spread is wide: over seeds 1-20, 40% of sphere runs end
      // between 1e-3 and 1 and 25% of Rosenbrock runs between 67 and 121 (within random search's
      // range, 92-635 over seeds 1-5), still improving slowly by the local walk when the budget
      // ends. The medians are 2-3x below the thresholds for these five seeds only; a change that
      // moves one seed from the fast group to the slow one can break them.
      {"bat",
       5000,
       5e-4,
       5000,
       5.0,
       {{{"population", "1"}},
        {{"f_min", "-1"}},
        {{"f_max", "0"}},
        {{"f_min", "3"}},
        {{"f_min", "1"}, {"f_max", "0.5"}},
        {{"alpha", "0"}},
        {{"alpha", "1.5"}},
        {{"gamma", "0"}},
        {{"gamma", "-1"}},
        {{"loudness", "0"}},
        {{"pulse_rate", "-0.1"}},
        {{"pulse_rate", "1.5"}},
        {{"walk_scale", "0"}}}},
      // Medians measured at 5,000 evaluations, thresholds about 3x: sphere:10 0.0081 and
      // rosenbrock:5 2.4 (random's: 14 and 181).
      {"ga",
       5000,
       0.025,
       5000,
       7.5,
       {{{"population", "1"}},
        {{"population", "0"}},
        {{"crossover_probability", "-0.1"}},
        {{"crossover_probability", "1.5"}},
        {{"crossover_eta", "0"}},
        {{"crossover_eta", "-1"}},
        {{"mutation_eta", "0"}},
        {{"mutation_rate", "-0.5"}},
        {{"elites", "50"}},
        {{"population", "10"}, {"elites", "12"}},
        {{"tournament_size", "0"}},
        {{"population", "10"}, {"tournament_size", "11"}}}},
      // The seed paper's FPA, as printed, is weak: its frequent global move takes 1% Lévy steps.
      // Measured median over seeds 1..5 (over seeds 1..30 in brackets): sphere:10 at 10,000
      // evaluations 3.97 (4.48; random 12.9); rosenbrock:5 at 50,000 5.43 (4.2, with a fifth of
      // the runs stalled above 14; random 98). Thresholds about 2.5x and 3x those. At 5,000
      // evaluations its rosenbrock:5 median, 160 (180), is not clearly better than random's
      // (291), and its upper quartile is worse (649 against 531), so that budget shows nothing.
      {"fpa",
       10000,
       10.0,
       50000,
       15.0,
       {{{"population", "0"}},
        {{"population", "1"}},
        {{"population", "2"}},
        {{"switch_probability", "-0.1"}},
        {{"switch_probability", "1.5"}},
        {{"lambda", "0"}},
        {{"lambda", "-1"}},
        {{"lambda", "2"}},
        {{"lambda", "2.5"}},
        {{"gamma", "0"}},
        {{"gamma", "-0.01"}},
        {{"flower_constancy", "-0.5"}},
        {{"flower_constancy", "1.5"}}}},
      // Yang's FPA. Measured median over seeds 1..5 (over seeds 1..30 in brackets): sphere:10 at
      // 5,000 evaluations 0.88 (0.84, worst 2.8; random 13.8); rosenbrock:5 at 10,000 1.23 (0.66,
      // worst 3.1; random 256). Thresholds about 3x those.
      {"fpa-yang",
       5000,
       2.5,
       10000,
       4.0,
       {{{"population", "0"}},
        {{"population", "1"}},
        {{"switch_probability", "-0.1"}},
        {{"switch_probability", "1.01"}},
        {{"lambda", "0"}},
        {{"lambda", "2"}},
        {{"lambda", "3"}},
        {{"gamma", "0"}},
        {{"gamma", "-1"}}}},
      // CMA-ES with IPOP restarts. Medians over seeds 1-5: sphere:10 at 2,000 evaluations 1.0e-11,
      // rosenbrock:5 at 5,000 1.0e-15 (worst 5e-12): each run converges until tolfun (1e-12) ends
      // it. Thresholds 5x and 1,000x those (the latter still asks for convergence to 1e-12).
      {"cmaes",
       2000,
       5e-11,
       5000,
       1e-12,
       {{{"population", "1"}},
        {{"population", "-2"}},
        {{"sigma0", "0"}},
        {{"sigma0", "1.5"}},
        {{"restarts", "always"}},
        {{"restarts", ""}},
        {{"population_increase", "0.5"}},
        {{"population_increase", "11"}},
        {{"covariance", "sparse"}},
        {{"tolfun", "-1"}},
        {{"tolx", "-1e-12"}},
        {{"max_condition", "1"}}}},
      // L-SHADE, its population reduced over the whole budget. Medians over seeds 1-5 at 5,000
      // evaluations: sphere:10 6.0e-5, rosenbrock:5 9.1e-4 (spread 3e-6 to 2e-3). Thresholds
      // about 3x.
      {"lshade",
       5000,
       2e-4,
       5000,
       3e-3,
       {{{"population_factor", "0"}},
        {{"population_factor", "-1"}},
        {{"min_population", "3"}},
        {{"memory_size", "0"}},
        {{"archive_rate", "-0.1"}},
        {{"pbest_rate", "0"}},
        {{"pbest_rate", "1.5"}},
        {{"min_population", "many"}}}},
#ifdef QUADTUNE_HAVE_CERES
      // Levenberg-Marquardt from its default random starts (forward differences for ceres):
      // sphere:10 in one or two steps from any start, rosenbrock:5 from most. Medians over seeds
      // 1..5 at 300 evaluations: sphere:10 8.5e-26 (ceres) and 5.7e-26 (ceres-autodiff);
      // rosenbrock:5 7.4e-24 and 4.9e-28, where ceres leaves seeds 1 and 3 at 3.2 and 103 (a
      // start that has not reached the valley's end within the budget). Before the defaults
      // changed (start=centre, central differences) the medians were 0 and 2.3e-21. It never
      // spends an evaluation on a Jacobian it cannot finish: one by differences takes n (forward)
      // or 2n (central).
      {"ceres",
       300,
       1e-20,
       300,
       1e-15,
       {{{"start", "middle"}},
        {{"max_iterations", "0"}},
        {{"function_tolerance", "-1"}},
        {{"gradient_tolerance", "-1e-3"}},
        {{"parameter_tolerance", "-1"}},
        {{"numeric_relative_step", "0"}},
        {{"numeric_relative_step", "0.5"}},
        {{"initial_trust_region_radius", "0"}},
        {{"irls", "maybe"}}},
       2},
      {"ceres-autodiff",
       300,
       1e-20,
       300,
       1e-15,
       {{{"start", ""}},
        {{"max_iterations", "0"}},
        {{"function_tolerance", "-1"}},
        {{"initial_trust_region_radius", "-1"}},
        {{"numeric_relative_step", "1e-6"}},  // only ceres has it
        {{"restarts", "2"}}}},
#endif
#ifdef QUADTUNE_HAVE_NLOPT
      // NLopt baselines, with their default start=random and restarts. Medians over seeds 1-5:
      // LN_BOBYQA sphere:10 at 1,000 evaluations 1e-44 and rosenbrock:5 at 5,000 2.8e-21, both
      // converged to roundoff, so the thresholds ask only for convergence; LN_SBPLX sphere:10 at
      // 1,000 1.3e-14 and rosenbrock:5 at 5,000 0.66 (spread 0.009-4.0: Subplex stalls in the
      // valley and the restarts begin again); GN_CRS2_LM sphere:10 at 5,000 2.7e-6 and
      // rosenbrock:5 at 5,000 4.6e-7. Thresholds about 3x the medians otherwise.
      {"nlopt:LN_BOBYQA", 1000, 1e-30, 5000, 1e-15, nlopt_invalid_options()},
      {"nlopt:LN_SBPLX", 1000, 4e-14, 5000, 2.0, nlopt_invalid_options()},
      {"nlopt:GN_CRS2_LM", 5000, 8e-6, 5000, 1.5e-6, nlopt_invalid_options()},
#endif
#ifdef QUADTUNE_HAVE_PAGMO
      // pagmo2's algorithms with pagmo's defaults (their ftol/xtol of 1e-6 stop runs, which then
      // restart). Medians over seeds 1-5 at 5,000 evaluations, sphere:10 and rosenbrock:5:
      // cmaes 1.8e-7 and 1.9e-7 (restarted after ftol), xnes 1.3e-5 and 2.3e-4 (spread 7e-8 to
      // 10), de 9.4e-5 and 1.7e-3, sade 8.1e-8 and 0.13, pso_gen 2.1e-7 and 0.66, sga 0.038 and
      // 4.9 (random's: 14 and 181). Thresholds about 3x.
      {"pagmo:cmaes", 5000, 6e-7, 5000, 6e-7,
       pagmo_invalid_options({{{"population", "4"}},
                              {{"cc", "1.5"}},
                              {{"cmu", "-0.5"}},
                              {{"sigma0", "0"}},
                              {{"ftol", "-1"}},
                              {{"F", "0.5"}}})},
      {"pagmo:xnes", 5000, 4e-5, 5000, 1e-3,
       pagmo_invalid_options({{{"population", "3"}},
                              {{"eta_mu", "0"}},
                              {{"eta_b", "2"}},
                              {{"sigma0", "1.5"}},
                              {{"xtol", "-1e-3"}}})},
      {"pagmo:de", 5000, 3e-4, 5000, 5e-3,
       pagmo_invalid_options({{{"population", "4"}},
                              {{"F", "1.5"}},
                              {{"CR", "-0.1"}},
                              {{"variant", "0"}},
                              {{"variant", "11"}},
                              {{"omega", "0.5"}}})},
      {"pagmo:sade", 5000, 3e-7, 5000, 0.4,
       pagmo_invalid_options(
           {{{"population", "6"}}, {{"variant", "19"}}, {{"variant_adptv", "3"}}, {{"F", "0.5"}}})},
      {"pagmo:pso_gen", 5000, 7e-7, 5000, 2.0,
       pagmo_invalid_options({{{"population", "1"}},
                              {{"omega", "1.5"}},
                              {{"eta1", "5"}},
                              {{"max_vel", "0"}},
                              {{"variant", "7"}},
                              {{"neighb_type", "5"}},
                              {{"neighb_param", "1"}},
                              {{"population", "3"}, {"neighb_param", "8"}}})},
      {"pagmo:sga", 5000, 0.12, 5000, 15.0,
       pagmo_invalid_options({{{"population", "1"}},
                              {{"cr", "2"}},
                              {{"eta_c", "0.5"}},
                              {{"m", "-1"}},
                              {{"param_s", "0"}},
                              {{"param_s", "21"}},
                              {{"crossover", "uniform"}},
                              {{"mutation", "cauchy"}},
                              {{"selection", "roulette"}},
                              {{"param_m", "0.5"}},
                              {{"crossover", "sbx"}, {"population", "21"}}})},
#endif
  };
  return cases;
}

}  // namespace quadtune::testing
