// The quadtune tool's backend tables (cli/backend_modules.h): each entry loads its module on the
// first call and forwards to the module's own table. The modules call back into the tool through
// the quadtune symbols it exports (cli/tool_exports.list).

#include "quadtune/cli/backend_modules.h"
#include "quadtune/optimizers/backends.h"

#ifdef QUADTUNE_HAVE_CERES
#include "quadtune/optimizers/ceres_optimizer.h"
#endif
#ifdef QUADTUNE_HAVE_PAGMO
#include "quadtune/optimizers/pagmo_mo_optimizer.h"
#include "quadtune/optimizers/pagmo_optimizer.h"
#endif
#ifdef QUADTUNE_HAVE_MPI
#include "quadtune/campaign/campaign_mpi.h"
#endif

namespace quadtune::cli {
namespace {

// The backend table of module `file_name`, loaded on the first call.
template <class Backend>
const Backend& backend(const char* file_name, const char* symbol, const char* what) {
  return *static_cast<const Backend*>(load_backend_entry(file_name, symbol, what));
}

#ifdef QUADTUNE_HAVE_CERES
Outcome run_ceres_module(Context& context, const CeresOptions& options,
                         CeresDerivatives derivatives) {
  static const OptimizerBackends& ceres = backend<OptimizerBackends>(
      QUADTUNE_CERES_MODULE, "quadtune_ceres_backend", "the ceres optimizers");
  return ceres.ceres(context, options, derivatives);
}
#endif

#ifdef QUADTUNE_HAVE_PAGMO
const OptimizerBackends& pagmo_module() {
  static const OptimizerBackends& pagmo = backend<OptimizerBackends>(
      QUADTUNE_PAGMO_MODULE, "quadtune_pagmo_backend", "the pagmo optimizers");
  return pagmo;
}

Outcome run_pagmo_module(const PagmoOptimizer& optimizer, Context& context) {
  return pagmo_module().pagmo(optimizer, context);
}

Outcome run_pagmo_multi_module(const PagmoMoOptimizer& optimizer, MultiObjectiveContext& context) {
  return pagmo_module().pagmo_multi(optimizer, context);
}
#endif

#ifdef QUADTUNE_HAVE_MPI
const MpiBackend& mpi_module() {
  static const MpiBackend& mpi =
      backend<MpiBackend>(QUADTUNE_MPI_MODULE, "quadtune_mpi_backend", "campaigns under MPI");
  return mpi;
}

// The tool initialises MPI only in the Session of a launched campaign, so before that only the
// launcher's environment can say so (asking MPI would load it for every campaign).
bool launched_module() {
  return mpi::launcher_environment();
}

mpi::SessionState open_session_module() {
  return mpi_module().open_session();
}

void close_session_module(const mpi::SessionState& state) {
  mpi_module().close_session(state);
}

std::optional<mpi::Failure> agree_module(const std::optional<mpi::Failure>& mine) {
  return mpi_module().agree(mine);
}

CampaignOutcome run_campaign_module(const CampaignConfig& config, const OptimizerRegistry& registry,
                                    const CampaignRunOptions& options, std::ostream& log) {
  return mpi_module().run_campaign(config, registry, options, log);
}
#endif

}  // namespace

const OptimizerBackends& module_backends() {
  static const OptimizerBackends backends{
#ifdef QUADTUNE_HAVE_CERES
      .ceres = &run_ceres_module,
#endif
#ifdef QUADTUNE_HAVE_PAGMO
      .pagmo = &run_pagmo_module,
      .pagmo_multi = &run_pagmo_multi_module,
#endif
  };
  return backends;
}

const MpiBackend* module_mpi() {
#ifdef QUADTUNE_HAVE_MPI
  static const MpiBackend mpi{&launched_module, &open_session_module, &close_session_module,
                              &agree_module, &run_campaign_module};
  return &mpi;
#else
  return nullptr;
#endif
}

}  // namespace quadtune::cli
