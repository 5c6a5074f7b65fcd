#pragma once

// Runs a campaign into a directory, safely interruptible (docs/guarantees.md):
//   DIR/campaign.json    the resolved config and provenance (git revision, compiler, host)
//   DIR/results.jsonl    one result record per finished cell, appended, flushed and fsynced
//                        only once the cell is complete
// Run again on the same DIR, it resumes: cells already in results.jsonl (by optimizer, options,
// problem and seed) are skipped, a partial last line left by a kill is discarded with a warning,
// and a different config is refused.
//
// Parallelism: --jobs N runs N cells at once, one thread each. Cells are independent and each
// owns its generator, so the records do not depend on N (only their order in the file does).
// Built with QUADTUNE_WITH_MPI, `mpirun -n K quadtune campaign ...` also spreads the cells over K
// ranks (campaign/campaign_mpi.h), with --jobs threads in each; rank 0 alone touches DIR.

#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "quadtune/campaign/campaign_config.h"
#include "quadtune/optimizers/registry.h"

namespace quadtune {

struct CampaignRunOptions {
  std::string out_dir;
  std::size_t jobs = 1;
  // Whether to show progress on stderr: a bar on a terminal, otherwise a line every few seconds.
  bool progress = true;
  // Only for tests: run at most this many cells, then stop as if interrupted (0 = all).
  std::size_t max_cells = 0;
  // Set to a signal's number (by a handler) to stop: no new cell starts, and the cells in flight
  // are abandoned at their next evaluation (their records are not written; they run again on
  // resume). Null: never.
  const std::atomic<int>* interrupt = nullptr;
  // Cells that evaluate one point at a time share SIMD lanes (campaign/shared_evaluator.h); the
  // records are the same either way, only faster (`--lane-sharing on|off`).
  bool lane_sharing = true;
};

struct CampaignOutcome {
  std::size_t total_cells = 0;
  std::size_t already_done = 0;  // found in results.jsonl
  std::size_t ran = 0;
  double wall_seconds = 0.0;
  int interrupted_by = 0;  // the signal that stopped the campaign before its last cell, or 0
};

// Throws std::invalid_argument for an unusable DIR (a different campaign, a corrupt record
// before the last line, an unwritable path, another campaign holding DIR's lock), and
// std::runtime_error when appending a record fails (the file then ends at its last complete
// record).
CampaignOutcome run_campaign(const CampaignConfig& config, const OptimizerRegistry& registry,
                             const CampaignRunOptions& options, std::ostream& log);

// The pieces run_campaign is made of, shared with the MPI runner (campaign/campaign_mpi.h).

// The writer's side of a campaign, the only code that touches DIR: it creates DIR, takes its lock
// (campaign/campaign_lock.h) for its lifetime, checks or writes campaign.json, reads the
// finished cells of results.jsonl (dropping a partial last line), then appends each finished
// cell's record (flushed and fsynced; campaign/results_file.h) and draws the progress.
// Throws std::invalid_argument from the constructor as run_campaign does.
class CampaignWriter {
 public:
  CampaignWriter(const CampaignConfig& config, const CampaignRunOptions& options,
                 std::ostream& log);
  ~CampaignWriter();
  CampaignWriter(const CampaignWriter&) = delete;
  CampaignWriter& operator=(const CampaignWriter&) = delete;

  // Every cell of the campaign, and the indices into it of those still to run, in order (at most
  // options.max_cells of them).
  const std::vector<CampaignCell>& cells() const;
  const std::vector<std::size_t>& remaining() const;

  // Appends one record (a JSON object on one line); `evaluations` feeds the progress rate. A
  // record of a cell already in results.jsonl is not appended (false, with a warning). From one
  // thread at a time. Throws std::runtime_error when the write fails.
  bool append(const std::string& record, std::size_t evaluations);
  // Draws the last progress line; the outcome counts the records appended as run.
  CampaignOutcome finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The share of `remaining` (indices into `cells`) that rank `rank` of `ranks` runs: every ranks-th
// entry, from the rank-th. Round robin over a grid ordered optimizer, problem, repetition gives
// each rank a mix of every optimizer and problem. run_campaign runs share_of(..., 0, 1).
std::vector<CampaignCell> share_of(const std::vector<CampaignCell>& cells,
                                   const std::vector<std::size_t>& remaining, std::size_t rank,
                                   std::size_t ranks);

// Called with each finished cell's record (one JSON line) and its evaluation count.
using RecordHandler = std::function<void(const std::string& record, std::size_t evaluations)>;

// Runs `cells` on `jobs` threads; with `lane_sharing`, on many more threads (cells in flight)
// that share SIMD lanes, with `jobs` cores simulating (campaign/shared_evaluator.h). The calling
// thread hands every finished cell's record to `on_record`, and while it waits calls `poll` (if
// given) every few milliseconds; `poll` returning true stops the threads: no new cell starts, and
// the cells in flight are abandoned at their next evaluation (no record). The first error, from a
// cell or from on_record, also stops them, and is returned (nullptr if none); after a cell's error,
// records of cells that finished before they saw the stop are still handed over, after an error of
// on_record none is.
std::exception_ptr run_cells(const CampaignConfig& config, const OptimizerRegistry& registry,
                             const std::vector<CampaignCell>& cells, std::size_t jobs,
                             const RecordHandler& on_record, const std::function<bool()>& poll = {},
                             bool lane_sharing = false);

// The signal number in options.interrupt, or 0.
int interrupt_signal(const CampaignRunOptions& options);

// A short description of the compiler that built quadtune, for provenance.
std::string compiler_description();

}  // namespace quadtune
