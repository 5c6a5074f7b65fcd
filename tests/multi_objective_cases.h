#pragma once

// Every multi-objective optimizer's entry in the standard multi-objective suite
// (tests/test_multi_objective_suite.cpp), as tests/optimizer_cases.h is for the single-objective
// one: adding a multi-objective optimizer takes one entry here, with its hypervolume threshold on
// a ZDT1 problem (zdt1:10, whose front random sampling never reaches, or zdt1:2) at a stated
// budget (the median over seeds 1..5 must exceed it) and option assignments that its validation
// must reject.

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "quadtune/optimizers/registry.h"

namespace quadtune::testing {

struct MultiObjectiveCase {
  std::string name;
  std::string zdt1;  // the problem: zdt1:10 or zdt1:2
  std::size_t zdt1_budget;
  double zdt1_hypervolume;  // median normalised hypervolume over seeds 1..5 (of 2/3)
  std::vector<std::vector<OptionAssignment>> invalid_options;
};

inline void PrintTo(const MultiObjectiveCase& c, std::ostream* os) {
  *os << c.name;
}

inline const std::vector<MultiObjectiveCase>& multi_objective_cases() {
  static const std::vector<MultiObjectiveCase> cases = {
      // Hypervolumes over seeds 1-5 at 4,000 evaluations, measured (median in brackets), of the
      // front's 0.667; the thresholds leave a margin of 3-13%. Random sampling's points on
      // zdt1:10 all lie beyond the nadir (g is about 5.5), its hypervolume 0 for every seed, so
      // its case is zdt1:2: 0.610-0.622 (0.617).
      {"random", "zdt1:2", 4000, 0.55, {{{"batch_size", "0"}}}},
      // 0.658-0.661 (0.660).
      {"nsga2",
       "zdt1:10",
       4000,
       0.64,
       {{{"population", "3"}},
        {{"crossover_probability", "1.5"}},
        {{"crossover_eta", "0"}},
        {{"mutation_eta", "-1"}},
        {{"mutation_rate", "-0.5"}}}},
      // Augmented Tchebycheff scalarisations of CMA-ES, 10 runs of 400 evaluations each:
      // 0.557-0.629 (0.619).
      {"scalarised:cmaes",
       "zdt1:10",
       4000,
       0.55,
       {{{"weight_vectors", "0"}},
        {{"scalarisation", "chebyshev"}},
        {{"rho", "2"}},
        {{"population", "1"}}}},  // the inner cmaes's own validation
#ifdef QUADTUNE_HAVE_PAGMO
      // pagmo's defaults (m = 0.01, eta_m = 50: little mutation): 0.514-0.655 (0.574).
      {"pagmo:nsga2",
       "zdt1:10",
       4000,
       0.5,
       {{{"population", "10"}},  // not a multiple of 4
        {{"population", "4"}},
        {{"cr", "1"}},
        {{"eta_c", "0.5"}},
        {{"m", "2"}},
        {{"eta_m", "200"}}}},
      // 0.649-0.656 (0.652).
      {"pagmo:moead",
       "zdt1:10",
       4000,
       0.62,
       {{{"neighbours", "1"}},
        {{"population", "20"}},  // not more than the 20 neighbours
        {{"weight_generation", "sobol"}},
        {{"decomposition", "max"}},
        {{"CR", "1.5"}},
        {{"realb", "-0.1"}}}},
      // 0.660-0.664 (0.664).
      {"pagmo:nspso",
       "zdt1:10",
       4000,
       0.64,
       {{{"population", "1"}},
        {{"omega", "1.5"}},
        {{"c1", "0"}},
        {{"v_coeff", "0"}},
        {{"leader_selection_range", "0"}},
        {{"diversity_mechanism", "crowding"}}}},
#endif
  };
  return cases;
}

}  // namespace quadtune::testing
