// pagmo:nsga2, pagmo:moead and pagmo:nspso's names and options: the checks of pagmo's
// constructors and evolve() made before a run, so that a bad value gets one line naming the
// option instead of an exception from inside libpagmo (or, for nspso, a read past its front).
// No pagmo header here.

#include <stdexcept>

#include "quadtune/optimizers/pagmo_checks.h"
#include "quadtune/optimizers/pagmo_mo_optimizer.h"
#include "quadtune/optimizers/pagmo_optimizer.h"
#include "quadtune/util/join.h"

namespace quadtune {
namespace {

using pagmo_checks::check;
using pagmo_checks::first_error;
using pagmo_checks::in;

std::vector<std::string> member_names() {
  std::vector<std::string> names;
  pagmo_checks::add_names<PagmoMoAlgorithm>(names);
  return names;
}

}  // namespace

std::string PagmoNsga2::validate() const {
  return first_error({check(cr >= 0.0 && cr < 1.0, "cr must lie in [0, 1)"),
                      check(in(eta_c, 1, 100), "eta_c must lie in [1, 100]"),
                      check(in(m, 0, 1), "m must lie in [0, 1]"),
                      check(in(eta_m, 1, 100), "eta_m must lie in [1, 100]")});
}

std::string PagmoNsga2::validate_population(std::size_t population) const {
  return check(population >= 8 && population % 4 == 0,
               "nsga2 needs a population that is a multiple of 4 and at least 8, got " +
                   std::to_string(population));
}

std::string PagmoMoead::validate() const {
  return first_error(
      {check(weight_generation == "grid" || weight_generation == "low discrepancy" ||
                 weight_generation == "random",
             "weight_generation must be grid, low discrepancy or random, got '" +
                 weight_generation + "'"),
       check(decomposition == "tchebycheff" || decomposition == "weighted" || decomposition == "bi",
             "decomposition must be tchebycheff, weighted or bi, got '" + decomposition + "'"),
       check(neighbours >= 2, "neighbours must be at least 2"),
       check(in(CR, 0, 1), "CR must lie in [0, 1]"), check(in(F, 0, 1), "F must lie in [0, 1]"),
       check(eta_m >= 0.0, "eta_m must be non-negative"),
       check(in(realb, 0, 1), "realb must lie in [0, 1]")});
}

std::string PagmoMoead::validate_population(std::size_t population) const {
  return check(population >= 3 && neighbours + 1 <= population,
               "moead needs a population larger than neighbours = " + std::to_string(neighbours) +
                   ", got " + std::to_string(population));
}

std::string PagmoNspso::validate() const {
  return first_error(
      {check(in(omega, 0, 1), "omega must lie in [0, 1]"), check(c1 > 0.0, "c1 must be positive"),
       check(c2 > 0.0, "c2 must be positive"), check(chi > 0.0, "chi must be positive"),
       check(v_coeff > 0.0 && v_coeff <= 1.0, "v_coeff must lie in (0, 1]"),
       check(leader_selection_range >= 1 && leader_selection_range <= 100,
             "leader_selection_range must be 1 to 100"),
       check(diversity_mechanism == "crowding distance" || diversity_mechanism == "niche count" ||
                 diversity_mechanism == "max min",
             "diversity_mechanism must be crowding distance, niche count or max min, got '" +
                 diversity_mechanism + "'")});
}

std::string PagmoNspso::validate_population(std::size_t population) const {
  return check(population >= 2, "nspso needs a population of at least 2");
}

std::string PagmoMoOptions::member() const {
  return std::visit([](const auto& a) -> std::string { return a.kName; }, algorithm);
}

std::string PagmoMoOptions::validate() const {
  return std::visit(
      [this](const auto& a) -> std::string {
        if (const std::string e = a.validate(); !e.empty()) return e;
        if (population > 1000000) return "population must be at most 1000000";
        return a.validate_population(population);
      },
      algorithm);
}

std::string PagmoMoOptimizer::name() const {
  return PagmoOptimizer::kPrefix + options_.member();
}

bool PagmoMoOptimizer::is_member(std::string_view member) {
  PagmoMoOptions options;
  return pagmo_checks::emplace_named(member, options.algorithm);
}

PagmoMoOptions PagmoMoOptimizer::defaults(std::string_view member) {
  PagmoMoOptions options;
  if (!pagmo_checks::emplace_named(member, options.algorithm))
    throw std::invalid_argument(
        std::string(PagmoOptimizer::kPrefix) + std::string(member) +
        ": unknown multi-objective pagmo algorithm (valid: " + join_names(member_names()) + ")");
  return options;
}

std::vector<OptimizerInfo> PagmoMoOptimizer::member_infos() {
  std::vector<OptimizerInfo> infos;
  for (const std::string& member : member_names()) {
    const PagmoMoOptions options = defaults(member);
    OptimizerInfo info{
        PagmoOptimizer::kPrefix + member,
        std::visit([](const auto& a) -> std::string { return a.kDescription; }, options.algorithm),
        option_docs(options),
        {}};
    info.single_objective = false;
    info.multi_objective = true;
    infos.push_back(std::move(info));
  }
  return infos;
}

}  // namespace quadtune
