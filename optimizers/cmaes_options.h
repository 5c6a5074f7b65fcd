#pragma once

// The options of `cmaes` (optimizers/cmaes.h), with their defaults and validation.

#include <cstddef>
#include <span>
#include <string>

#include "quadtune/optimizers/options.h"

namespace quadtune {

// What cmaes does when a run ends before the budget: none ends there; ipop restarts with lambda
// grown by population_increase (Auger & Hansen 2005); bipop alternates such large populations with
// small ones (Hansen 2009). Not optimizers/choices.h's Restarts: these grow the population.
enum class CmaesRestarts { kNone, kIpop, kBipop };
inline constexpr OptionName<CmaesRestarts> kCmaesRestartsNames[] = {
    {CmaesRestarts::kNone, "none"},
    {CmaesRestarts::kIpop, "ipop"},
    {CmaesRestarts::kBipop, "bipop"}};
constexpr std::span<const OptionName<CmaesRestarts>> option_names(CmaesRestarts) {
  return kCmaesRestartsNames;
}

// full, or diagonal (sep-CMA-ES, Ros & Hansen 2008).
enum class Covariance { kFull, kDiagonal };
inline constexpr OptionName<Covariance> kCovarianceNames[] = {{Covariance::kFull, "full"},
                                                              {Covariance::kDiagonal, "diagonal"}};
constexpr std::span<const OptionName<Covariance>> option_names(Covariance) {
  return kCovarianceNames;
}

struct CmaesOptions {
  // lambda of the first run; 0 for Hansen's default 4 + floor(3 ln n).
  std::size_t population = 0;
  // The initial step size as a fraction of the box width: the search runs in the box scaled to
  // [0, 1]^n, so sigma0 is the same fraction of every coordinate's range. 0.3 puts the box within
  // about m +- 2 sigma0 of any start (Hansen's advice for the initial step).
  double sigma0 = 0.3;
  CmaesRestarts restarts = CmaesRestarts::kIpop;
  double population_increase = 2.0;  // IPOP (and BIPOP's large regime) factor on lambda
  Covariance covariance = Covariance::kFull;
  // Stopping criteria of one run (Hansen 2016, appendix B.3): the function-value spread and the
  // step length (as a fraction of the box width) below which a run ends, and the largest
  // condition number of C.
  double tolfun = 1e-12;
  double tolx = 1e-12;
  double max_condition = 1e14;

  template <class Visitor>
  void visit(Visitor& v) {
    v("population", population, "lambda of the first run; 0 for 4 + floor(3 ln n)");
    v("sigma0", sigma0, "initial step size as a fraction of the box width");
    v("restarts", restarts,
      "none, ipop (lambda grows by population_increase at each restart) or bipop (alternates "
      "large and small populations)");
    v("population_increase", population_increase, "factor on lambda at each large restart");
    v("covariance", covariance, "full, or diagonal (sep-CMA-ES: a diagonal C, faster learning)");
    v("tolfun", tolfun, "a run ends when its recent function values span less than this");
    v("tolx", tolx, "a run ends when every step is below this fraction of the box width");
    v("max_condition", max_condition, "a run ends when C's condition number exceeds this");
  }
  std::string validate() const;
};

}  // namespace quadtune
