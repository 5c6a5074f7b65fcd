// Every optimizer that ships with quadtune: one line each, in the order `quadtune list` shows.

#include "optimizers/bat.h"
#include "optimizers/cmaes.h"
#ifdef QUADTUNE_HAVE_CERES
#include "optimizers/ceres_optimizer.h"
#endif
#include "optimizers/fpa.h"
#include "optimizers/fpa_yang.h"
#include "optimizers/genetic_algorithm.h"
#include "optimizers/lshade.h"
#ifdef QUADTUNE_HAVE_NLOPT
#include "optimizers/nlopt_optimizer.h"
#endif
#ifdef QUADTUNE_HAVE_PAGMO
#include "optimizers/pagmo_optimizer.h"
#endif
#include "optimizers/pso.h"
#ifdef QUADTUNE_HAVE_PYTHON
#include "optimizers/python_optimizer.h"
#endif
#include "optimizers/random_search.h"
#include "optimizers/registry.h"

namespace quadtune {

OptimizerRegistry builtin_optimizers() {
  OptimizerRegistry registry;
  registry.add<Fpa>();
  registry.add<FpaYang>();
  registry.add<GeneticAlgorithm>();
  registry.add<ParticleSwarm>();
  registry.add<BatAlgorithm>();
  registry.add<RandomSearch>();
  registry.add<Cmaes>();
  registry.add<Lshade>();
#ifdef QUADTUNE_HAVE_CERES
  registry.add<CeresNumeric>();
  registry.add<CeresAutodiff>();
#endif
#ifdef QUADTUNE_HAVE_NLOPT
  registry.add_family(
      NloptOptimizer::kPrefix,
      {NloptOptimizer::kName, NloptOptimizer::kDescription, option_docs(NloptOptions{})},
      [](std::string_view algorithm, std::span<const OptionAssignment> assignments) {
        const NloptOptions defaults;
        const NloptOptimizer named(algorithm, defaults);  // an unknown name fails first
        NloptOptimizer nlopt(
            algorithm, OptimizerRegistry::resolve_options<NloptOptions>(named.name(), assignments));
        const std::string name = nlopt.name();
        return Optimizer(std::move(nlopt), name);
      });
#endif
#ifdef QUADTUNE_HAVE_PAGMO
  registry.add_family(
      PagmoOptimizer::kPrefix,
      {PagmoOptimizer::kName, PagmoOptimizer::kDescription, {}, PagmoOptimizer::member_infos()},
      [](std::string_view member, std::span<const OptionAssignment> assignments) {
        const PagmoOptions defaults = PagmoOptimizer::defaults(member);  // an unknown name first
        PagmoOptimizer pagmo(OptimizerRegistry::resolve_options<PagmoOptions>(
            std::string(PagmoOptimizer::kPrefix) + std::string(member), assignments, defaults));
        const std::string name = pagmo.name();
        return Optimizer(std::move(pagmo), name);
      });
#endif
#ifdef QUADTUNE_HAVE_PYTHON
  registry.add_family(PythonOptimizer::kPrefix,
                      {PythonOptimizer::kName, PythonOptimizer::kDescription, {}},
                      [](std::string_view member, std::span<const OptionAssignment> assignments) {
                        PythonOptimizer python(member, assignments);
                        const std::string name = python.name();
                        return Optimizer(std::move(python), name);
                      });
#endif
  return registry;
}

}  // namespace quadtune
