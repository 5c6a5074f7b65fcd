// pagmo:<algorithm>'s names and options: the checks of pagmo's constructors and evolve() made
// before a run, so that a bad value gets one line naming the option instead of an exception
// from inside libpagmo (or, for pso's topology, a crash). No pagmo header here.

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "quadtune/optimizers/pagmo_checks.h"
#include "quadtune/optimizers/pagmo_optimizer.h"
#include "quadtune/util/join.h"

namespace quadtune {
namespace {

using pagmo_checks::check;
using pagmo_checks::first_error;
using pagmo_checks::in;

// -1 (pagmo's automatic value) or a value in [0, 1] (or (0, 1] when open_low).
std::string automatic_or(const char* key, double x, bool open_low) {
  if (x == -1.0 || (in(x, 0, 1) && !(open_low && x == 0.0))) return "";
  return std::string(key) + " must be -1 (automatic) or in " + (open_low ? "(0, 1]" : "[0, 1]") +
         ", got " + std::to_string(x);
}

}  // namespace

std::string PagmoTolerances::validate_tolerances() const {
  return first_error({check(ftol >= 0.0, "ftol must be non-negative (0 disables it)"),
                      check(xtol >= 0.0, "xtol must be non-negative (0 disables it)")});
}

std::string PagmoCmaes::validate() const {
  return first_error({automatic_or("cc", cc, false), automatic_or("cs", cs, false),
                      automatic_or("c1", c1, false), automatic_or("cmu", cmu, false),
                      check(sigma0 > 0.0 && sigma0 <= 1.0, "sigma0 must lie in (0, 1]"),
                      validate_tolerances()});
}

std::string PagmoXnes::validate() const {
  return first_error({automatic_or("eta_mu", eta_mu, true),
                      automatic_or("eta_sigma", eta_sigma, true),
                      automatic_or("eta_b", eta_b, true), automatic_or("sigma0", sigma0, true),
                      validate_tolerances()});
}

std::string PagmoDe::validate() const {
  return first_error(
      {check(in(F, 0, 1), "F must lie in [0, 1]"), check(in(CR, 0, 1), "CR must lie in [0, 1]"),
       check(variant >= 1 && variant <= 10, "variant must be 1 to 10"), validate_tolerances()});
}

std::string PagmoSade::validate() const {
  return first_error(
      {check(variant >= 1 && variant <= 18, "variant must be 1 to 18"),
       check(variant_adptv == 1 || variant_adptv == 2, "variant_adptv must be 1 (jDE) or 2 (iDE)"),
       validate_tolerances()});
}

std::vector<unsigned> PagmoDe1220::variants() const {
  std::vector<unsigned> out;
  std::string_view rest = allowed_variants;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    unsigned v = 0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || error != std::errc() || end != item.data() + item.size() || v < 1 || v > 18)
      return {};
    out.push_back(v);
    if (comma == std::string_view::npos) return out;
    rest = rest.substr(comma + 1);
  }
}

std::string PagmoDe1220::validate() const {
  return first_error(
      {check(!variants().empty(),
             "allowed_variants must be a comma-separated list of variants 1 to 18, got '" +
                 allowed_variants + "'"),
       check(variant_adptv == 1 || variant_adptv == 2, "variant_adptv must be 1 (jDE) or 2 (iDE)"),
       validate_tolerances()});
}

std::string PagmoSwarm::validate() const {
  return first_error(
      {check(in(omega, 0, 1), "omega must lie in [0, 1]"),
       check(in(eta1, 0, 4), "eta1 must lie in [0, 4]"),
       check(in(eta2, 0, 4), "eta2 must lie in [0, 4]"),
       check(max_vel > 0.0 && max_vel <= 1.0, "max_vel must lie in (0, 1]"),
       check(variant >= 1 && variant <= 6, "variant must be 1 to 6"),
       check(neighb_type >= 1 && neighb_type <= 4, "neighb_type must be 1 to 4"),
       check(neighb_param >= 1, "neighb_param must be at least 1"),
       // The ring of pagmo's lbest topology is empty with fewer than 2 neighbours, and pagmo
       // then reads past it.
       check(neighb_type != 2 || neighb_param >= 2,
             "neighb_param must be at least 2 with the lbest topology (neighb_type=2)")});
}

std::string PagmoSwarm::validate_population(std::size_t population) const {
  // pagmo's ring wraps indices by one population only.
  return check(neighb_type != 2 || neighb_param / 2 <= population,
               "the lbest topology needs a population of at least neighb_param / 2 = " +
                   std::to_string(neighb_param / 2));
}

std::string PagmoSga::validate() const {
  const bool polynomial = mutation == "polynomial";
  return first_error(
      {check(in(cr, 0, 1), "cr must lie in [0, 1]"),
       check(in(eta_c, 1, 100), "eta_c must lie in [1, 100]"),
       check(in(m, 0, 1), "m must lie in [0, 1]"),
       check(param_s >= 1, "param_s must be at least 1"),
       check(crossover == "exponential" || crossover == "binomial" || crossover == "single" ||
                 crossover == "sbx",
             "crossover must be exponential, binomial, single or sbx, got '" + crossover + "'"),
       check(polynomial || mutation == "gaussian" || mutation == "uniform",
             "mutation must be polynomial, gaussian or uniform, got '" + mutation + "'"),
       check(selection == "tournament" || selection == "truncated",
             "selection must be tournament or truncated, got '" + selection + "'"),
       check(!polynomial || in(param_m, 1, 100),
             "param_m (polynomial mutation's distribution index) must lie in [1, 100]"),
       check(polynomial || in(param_m, 0, 1), "param_m (the mutation width) must lie in [0, 1]")});
}

std::string PagmoSga::validate_population(std::size_t population) const {
  return first_error(
      {check(param_s <= population,
             "param_s must be at most the population, " + std::to_string(population)),
       check(crossover != "sbx" || population % 2 == 0, "sbx crossover needs an even population")});
}

std::string PagmoBeeColony::validate() const {
  return check(limit >= 1, "limit must be at least 1");
}

std::string PagmoIhs::validate() const {
  return first_error({check(in(phmcr, 0, 1), "phmcr must lie in [0, 1]"),
                      check(in(ppar_min, 0, 1), "ppar_min must lie in [0, 1]"),
                      check(in(ppar_max, 0, 1), "ppar_max must lie in [0, 1]"),
                      check(ppar_min <= ppar_max, "ppar_min must not exceed ppar_max"),
                      check(bw_min > 0.0, "bw_min must be positive"),
                      check(bw_max >= bw_min, "bw_max must be at least bw_min")});
}

std::string PagmoSimulatedAnnealing::validate() const {
  return first_error(
      {check(Ts > 0.0, "Ts must be positive"),
       check(Tf > 0.0 && Tf <= Ts, "Tf must lie in (0, Ts]"),
       check(n_range_adj >= 1, "n_range_adj must be at least 1"),
       check(bin_size >= 1, "bin_size must be at least 1"),
       check(start_range > 0.0 && start_range <= 1.0, "start_range must lie in (0, 1]")});
}

std::string PagmoGaco::validate() const {
  return first_error({check(ker >= 1, "ker must be at least 1"),
                      check(q > 0.0, "q must be positive"),
                      check(acc >= 0.0, "acc must be non-negative"),
                      check(threshold >= 1, "threshold must be at least 1"),
                      check(n_gen_mark >= 1, "n_gen_mark must be at least 1"),
                      check(focus >= 0.0, "focus must be non-negative")});
}

std::string PagmoGaco::validate_population(std::size_t population) const {
  return check(ker <= population, "gaco needs a population of at least ker = " +
                                      std::to_string(ker) + ", got " + std::to_string(population));
}

std::string PagmoCompass::validate_compass() const {
  return first_error(
      {check(start_range > 0.0 && start_range <= 1.0, "start_range must lie in (0, 1]"),
       check(stop_range >= 0.0 && stop_range < start_range,
             "stop_range must lie in [0, start_range)"),
       check(reduction_coeff > 0.0 && reduction_coeff < 1.0,
             "reduction_coeff must lie in (0, 1)")});
}

std::string PagmoMbh::validate() const {
  return first_error({check(stop >= 1, "stop must be at least 1"),
                      check(perturb > 0.0 && perturb <= 1.0, "perturb must lie in (0, 1]"),
                      validate_compass()});
}

std::string PagmoOptions::member() const {
  return std::visit([](const auto& a) -> std::string { return a.kName; }, algorithm);
}

std::string PagmoOptions::validate() const {
  return std::visit(
      [this](const auto& a) -> std::string {
        using A = std::decay_t<decltype(a)>;
        if (const std::string e = a.validate(); !e.empty()) return e;
        // 0 asks cmaes and xnes for their automatic size, which meets their minimum.
        if (!(A::kDefaultPopulation == 0 && population == 0) && population < A::kMinPopulation)
          return std::string(A::kName) + " needs a population of at least " +
                 std::to_string(A::kMinPopulation) + ", got " + std::to_string(population);
        if (population > 1000000) return "population must be at most 1000000";
        if constexpr (requires { a.validate_population(population); })
          return a.validate_population(population);
        return "";
      },
      algorithm);
}

std::size_t PagmoOptimizer::population_size(std::size_t dimension) const {
  if (options_.population > 0) return options_.population;
  // Hansen's default lambda for cmaes and xnes, at least pagmo's minimum of 5.
  const double n = static_cast<double>(std::max<std::size_t>(dimension, 1));
  return std::max<std::size_t>(5, 4 + static_cast<std::size_t>(std::floor(3.0 * std::log(n))));
}

std::vector<std::string> PagmoOptimizer::member_names() {
  std::vector<std::string> names;
  pagmo_checks::add_names<PagmoAlgorithm>(names);
  return names;
}

PagmoOptions PagmoOptimizer::defaults(std::string_view member) {
  PagmoOptions options;
  if (!pagmo_checks::emplace_named(member, options.algorithm))
    throw std::invalid_argument(std::string(kPrefix) + std::string(member) +
                                ": unknown pagmo algorithm (valid: " + join_names(member_names()) +
                                ")");
  options.population =
      std::visit([](const auto& a) { return std::decay_t<decltype(a)>::kDefaultPopulation; },
                 options.algorithm);
  return options;
}

std::vector<OptimizerInfo> PagmoOptimizer::member_infos() {
  std::vector<OptimizerInfo> infos;
  for (const std::string& member : member_names()) {
    const PagmoOptions options = defaults(member);
    const std::string description =
        std::visit([](const auto& a) -> std::string { return a.kDescription; }, options.algorithm);
    infos.push_back({kPrefix + member, description, option_docs(options), {}});
  }
  return infos;
}

}  // namespace quadtune
