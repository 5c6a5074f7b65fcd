// Every optimizer that ships with quadtune: one line each, in the order `quadtune list` shows.

#include "quadtune/optimizers/bat.h"
#include "quadtune/optimizers/cmaes.h"
#ifdef QUADTUNE_HAVE_CERES
#include "quadtune/optimizers/ceres_optimizer.h"
#endif
#include "quadtune/optimizers/fpa.h"
#include "quadtune/optimizers/fpa_yang.h"
#include "quadtune/optimizers/genetic_algorithm.h"
#include "quadtune/optimizers/lshade.h"
#include "quadtune/optimizers/nsga2.h"
#ifdef QUADTUNE_HAVE_NLOPT
#include "quadtune/optimizers/nlopt_optimizer.h"
#endif
#ifdef QUADTUNE_HAVE_PAGMO
#include "quadtune/optimizers/pagmo_mo_optimizer.h"
#include "quadtune/optimizers/pagmo_optimizer.h"
#endif
#include "quadtune/optimizers/pso.h"
#ifdef QUADTUNE_HAVE_PYTHON
#include "quadtune/optimizers/python_optimizer.h"
#endif
#include "quadtune/optimizers/random_search.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/optimizers/scalarised.h"
#include "quadtune/util/join.h"

namespace quadtune {

#ifdef QUADTUNE_HAVE_PAGMO
namespace {

// The pagmo:<algorithm> family, its single- and multi-objective members.
void add_pagmo(OptimizerRegistry& registry, const OptimizerBackends& backends) {
  std::vector<OptimizerInfo> pagmo_members = PagmoOptimizer::member_infos();
  for (OptimizerInfo& info : PagmoMoOptimizer::member_infos())
    pagmo_members.push_back(std::move(info));
  OptimizerInfo pagmo_info{PagmoOptimizer::kName, PagmoOptimizer::kDescription, {}, pagmo_members};
  pagmo_info.multi_objective = true;  // its nsga2, moead and nspso
  registry.add_family(
      PagmoOptimizer::kPrefix, std::move(pagmo_info),
      [pagmo_members, backends](std::string_view member,
                                std::span<const OptionAssignment> assignments) {
        const std::string name = std::string(PagmoOptimizer::kPrefix) + std::string(member);
        if (PagmoMoOptimizer::is_member(member)) {
          PagmoMoOptimizer pagmo(OptimizerRegistry::resolve_options<PagmoMoOptions>(
                                     name, assignments, PagmoMoOptimizer::defaults(member)),
                                 backends.pagmo_multi);
          return Optimizer(std::move(pagmo), name);
        }
        PagmoOptions defaults;
        try {
          defaults = PagmoOptimizer::defaults(member);  // an unknown name first
        } catch (const std::invalid_argument&) {
          throw std::invalid_argument(
              name + ": unknown pagmo algorithm (valid: " +
              join_names(pagmo_members,
                         [](const OptimizerInfo& i) {
                           return i.name.substr(std::string_view(PagmoOptimizer::kPrefix).size());
                         }) +
              ")");
        }
        PagmoOptimizer pagmo(
            OptimizerRegistry::resolve_options<PagmoOptions>(name, assignments, defaults),
            backends.pagmo);
        return Optimizer(std::move(pagmo), name);
      });
}

}  // namespace
#endif

OptimizerRegistry builtin_optimizers(const OptimizerBackends& backends) {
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
  if (backends.ceres) {
    registry.add<CeresNumeric>(backends.ceres);
    registry.add<CeresAutodiff>(backends.ceres);
  }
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
  if (backends.pagmo && backends.pagmo_multi) add_pagmo(registry, backends);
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
  registry.add<Nsga2>();
  {
    OptimizerInfo info{Scalarised::kName, Scalarised::kDescription,
                       option_docs(ScalarisedOptions{})};
    info.single_objective = false;
    info.multi_objective = true;
    registry.add_wrapper_family(Scalarised::kPrefix, std::move(info), &Scalarised::make);
  }
  return registry;
}

}  // namespace quadtune
