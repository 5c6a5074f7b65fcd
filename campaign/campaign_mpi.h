#pragma once

// `quadtune campaign` under MPI (built with QUADTUNE_WITH_MPI): `mpirun -n K quadtune campaign
// CONFIG --out DIR [--jobs N]` spreads the cells over K ranks, each running its share on N
// threads (--jobs is per rank).
//
// Rank 0 is the one writer and the only rank that touches DIR. It prepares DIR exactly as
// run_campaign does (campaign.json checked or written, the finished cells of results.jsonl read,
// a partial last line dropped) and broadcasts the indices of the cells that remain. The
// distribution is static: rank r runs every K-th remaining cell from the r-th (share_of), so no
// rank waits for work. Ranks 1..K-1 send each finished cell's record to rank 0 as JSON text
// (MPI_Send), and rank 0 appends it with the same writer as a single process, flushed and fsynced,
// between its own cells. So a killed MPI campaign loses only the cells in flight, it resumes under
// mpirun or without it, and its records equal a single process's (but for wall_s and the order of
// the lines).
//
// No rank is ever left waiting on an error: every point at which a rank can fail is followed by
// an exchange all ranks take part in, and then every rank throws the same exception. A failing
// cell, or SIGINT/SIGTERM on any rank (CampaignRunOptions::interrupt; a rank reports it to rank
// 0 in its kDone), stops every rank, abandoning the cells in flight; after a signal every rank
// returns an outcome whose interrupted_by names it.
//
// Only the main thread of each rank calls MPI (MPI_THREAD_FUNNELED). Waits poll with MPI_Iprobe
// and short sleeps instead of blocking in MPI_Recv, which in Open MPI spins and would take a core
// from the cells.

#include <optional>
#include <ostream>
#include <string>

#include "quadtune/campaign/campaign.h"

namespace quadtune {
namespace mpi {

// Whether this process's environment names an MPI launcher (mpirun or mpiexec of Open MPI or
// MPICH, Slurm's srun): no MPI call (campaign/mpi_launcher.cpp).
bool launcher_environment();

// Whether this process was started by an MPI launcher (launcher_environment) or its program
// initialised MPI already. Without either, `quadtune campaign` runs as a single process and never
// initialises MPI.
bool launched();

// The rank the launcher gave this process, read from its environment before MPI is initialised
// (0 if not launched; campaign/mpi_launcher.cpp).
int launcher_rank();

// What Session holds: whether it initialised MPI, and this process's rank among how many.
struct SessionState {
  bool owned = false;
  int rank = 0;
  int size = 1;
};
// Session's MPI calls.
SessionState open_session();
void close_session(const SessionState& state);

// A failure the ranks agree on: a status and a message.
struct Failure {
  int status = 1;
  std::string message;
  int rank = 0;  // the rank it happened on, as agree() found it
};

// Collective over MPI_COMM_WORLD: each rank passes its own failure, if any, and every rank gets
// back that of the lowest failing rank (none if no rank failed), with its rank.
std::optional<Failure> agree(const std::optional<Failure>& mine);

}  // namespace mpi

// Collective over MPI_COMM_WORLD: run_campaign with the cells spread over the ranks, as described
// above. Only rank 0 writes to `log` and draws progress. Every rank returns the same outcome, or
// throws the same exception: std::invalid_argument for an unusable DIR, as run_campaign, or for
// ranks that parsed different configs; std::runtime_error otherwise.
CampaignOutcome run_campaign_mpi(const CampaignConfig& config, const OptimizerRegistry& registry,
                                 const CampaignRunOptions& options, std::ostream& log);

// The functions above as a table, through which `quadtune campaign` runs under MPI (run_cli,
// cli/cli.h): linked_mpi() calls them directly; the quadtune tool installs its own table, which
// loads them from a module when first used (cli/backend_modules.h).
struct MpiBackend {
  bool (*launched)();
  mpi::SessionState (*open_session)();
  void (*close_session)(const mpi::SessionState&);
  std::optional<mpi::Failure> (*agree)(const std::optional<mpi::Failure>&);
  CampaignOutcome (*run_campaign)(const CampaignConfig&, const OptimizerRegistry&,
                                  const CampaignRunOptions&, std::ostream&);
};
const MpiBackend& linked_mpi();  // in campaign_mpi.cpp: a program that refers to it links MPI

namespace mpi {

// Initialises MPI (MPI_THREAD_FUNNELED) through `backend` unless the program did already, and
// finalises it on destruction if it initialised it. MPI cannot be initialised twice in a process:
// a second Session after the first one finalised throws std::runtime_error.
class Session {
 public:
  explicit Session(const MpiBackend& backend) : backend_(backend), state_(backend.open_session()) {}
  ~Session() { backend_.close_session(state_); }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return state_.rank; }
  int size() const { return state_.size; }

 private:
  const MpiBackend& backend_;
  SessionState state_;
};

}  // namespace mpi

}  // namespace quadtune
