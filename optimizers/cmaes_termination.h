#pragma once

// When one CMA-ES run ends, so that `cmaes` restarts (or stops): the criteria of N. Hansen, "The
// CMA Evolution Strategy: A Tutorial", arXiv:1604.00772, 2016, appendix B.3, as A. Auger and
// N. Hansen, "A Restart CMA Evolution Strategy With Increasing Population Size", CEC 2005, use them
// for IPOP, and the stagnation test of N. Hansen, "Benchmarking a BI-Population CMA-ES on the
// BBOB-2009 Function Testbed", GECCO 2009 workshops:
//
//   condition       cond(C) > max_condition (or an eigenvalue that is not positive)
//   tolfun          the best values of the last 10 + ceil(30 n / lambda) generations and every
//   value
//                   of the current one span less than tolfun
//   equalfunvalues  the best values of those generations are all equal
//   tolx            sigma |p_c,i| and sigma sqrt(C_ii) are below tolx for every i
//   noeffectaxis    adding 0.1 sigma sqrt(lambda_i) b_i (i = generation mod n) leaves m unchanged
//   noeffectcoord   adding 0.2 sigma sqrt(C_ii) to m_i leaves it unchanged, for some i
//   stagnation      over the last 20% of the generations (at least 120 + 30 n / lambda, at most
//                   20,000), the medians of the most recent 30% of both the best and the median
//                   values are no better than those of the first 30%
//   tolupsigma      sigma max sqrt(lambda_i) exceeds 1e20 sigma0 (a step size out of control)
//
// The values are the raw objective values, not those with the boundary penalty.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "quadtune/optimizers/cmaes_options.h"
#include "quadtune/optimizers/cmaes_state.h"

namespace quadtune {

class CmaesTermination {
 public:
  CmaesTermination(const CmaesOptions& options, const CmaesParameters& parameters, double sigma0);

  // After each update, with the generation's raw values: "" while the run goes on, else the
  // name of the criterion that ends it.
  std::string check(const CmaesState& state, std::span<const double> values);

 private:
  std::string check_values(std::span<const double> values) const;
  std::string check_steps(const CmaesState& state) const;

  const CmaesOptions& options_;
  std::size_t n_;
  std::size_t window_;              // 10 + ceil(30 n / lambda)
  std::size_t stagnation_minimum_;  // 120 + 30 n / lambda
  double sigma0_;
  std::vector<double> best_, median_;  // per generation
};

}  // namespace quadtune
