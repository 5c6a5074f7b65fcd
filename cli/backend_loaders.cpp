// The quadtune tool's Ceres, pagmo and MPI backends, loaded on demand (cli/backend_modules.h).
//
// This file defines the backends' entry points that the rest of quadtune calls (run_ceres,
// PagmoOptimizer::run, the MPI functions of campaign/campaign_mpi.h), each forwarding to the
// same function in the backend's module. It is linked into the tool ahead of libquadtune.a, so
// the linker takes these definitions and never the archive's direct ones (ceres_optimizer.cpp,
// pagmo_adapter.cpp, campaign_mpi.cpp); with --as-needed, the libraries that only those needed
// are then left out of the tool. A direct definition that something else still needs would be
// linked too, and clash with these: the link fails rather than loading a backend twice.
// The modules call back into the tool through the quadtune symbols it exports
// (cli/tool_exports.list).

#include "cli/backend_modules.h"

#ifdef QUADTUNE_HAVE_CERES
#include "optimizers/ceres_optimizer.h"
#endif
#ifdef QUADTUNE_HAVE_PAGMO
#include "optimizers/pagmo_mo_optimizer.h"
#include "optimizers/pagmo_optimizer.h"
#endif
#ifdef QUADTUNE_HAVE_MPI
#include "campaign/campaign_mpi.h"
#endif

namespace quadtune {
namespace {

// The backend table of module `file_name`, loaded on the first call.
template <class Backend>
const Backend& backend(const char* file_name, const char* symbol, const char* what) {
  return *static_cast<const Backend*>(cli::load_backend_entry(file_name, symbol, what));
}

}  // namespace

#ifdef QUADTUNE_HAVE_CERES
Outcome run_ceres(Context& context, const CeresOptions& options, CeresDerivatives derivatives) {
  static const CeresBackend& ceres = backend<CeresBackend>(
      QUADTUNE_CERES_MODULE, "quadtune_ceres_backend", "the ceres optimizers");
  return ceres.run(context, options, derivatives);
}
#endif

#ifdef QUADTUNE_HAVE_PAGMO
namespace {

const PagmoBackend& pagmo_backend() {
  static const PagmoBackend& pagmo = backend<PagmoBackend>(
      QUADTUNE_PAGMO_MODULE, "quadtune_pagmo_backend", "the pagmo optimizers");
  return pagmo;
}

}  // namespace

Outcome PagmoOptimizer::run(Context& context) const {
  return pagmo_backend().run(*this, context);
}

Outcome PagmoMoOptimizer::run(MultiObjectiveContext& context) const {
  return pagmo_backend().run_multi(*this, context);
}
#endif

#ifdef QUADTUNE_HAVE_MPI
namespace {

const MpiBackend& mpi_backend() {
  static const MpiBackend& mpi =
      backend<MpiBackend>(QUADTUNE_MPI_MODULE, "quadtune_mpi_backend", "campaigns under MPI");
  return mpi;
}

}  // namespace

namespace mpi {

// The tool initialises MPI only in the Session of a launched campaign, so before that only the
// launcher's environment can say so (asking MPI would load it for every campaign).
bool launched() {
  return launcher_environment();
}

SessionState open_session() {
  return mpi_backend().open_session();
}

void close_session(const SessionState& state) {
  mpi_backend().close_session(state);
}

std::optional<Failure> agree(const std::optional<Failure>& mine) {
  return mpi_backend().agree(mine);
}

}  // namespace mpi

CampaignOutcome run_campaign_mpi(const CampaignConfig& config, const OptimizerRegistry& registry,
                                 const CampaignRunOptions& options, std::ostream& log) {
  return mpi_backend().run_campaign(config, registry, options, log);
}
#endif

}  // namespace quadtune
