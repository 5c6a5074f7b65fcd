#pragma once

// Runs a campaign into a directory, safely interruptible (DESIGN.md section 9):
//   DIR/campaign.json    the resolved config and provenance (git revision, compiler, host)
//   DIR/results.jsonl    one result record per finished cell, appended, flushed and fsynced
//                        only once the cell is complete
// Run again on the same DIR, it resumes: cells already in results.jsonl (by optimizer, options,
// problem and seed) are skipped, a partial last line left by a kill is discarded with a warning,
// and a different config is refused.
//
// Parallelism: --jobs N runs N cells at once, one thread each. Cells are independent and each
// owns its generator, so the records do not depend on N (only their order in the file does).

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>

#include "benchmarks/campaign_config.h"
#include "optimizers/registry.h"

namespace quadtune {

struct CampaignRunOptions {
  std::string out_dir;
  std::size_t jobs = 1;
  // Whether to show progress on stderr: a bar on a terminal, otherwise a line every few seconds.
  bool progress = true;
  // Only for tests: run at most this many cells, then stop as if interrupted (0 = all).
  std::size_t max_cells = 0;
};

struct CampaignOutcome {
  std::size_t total_cells = 0;
  std::size_t already_done = 0;  // found in results.jsonl
  std::size_t ran = 0;
  double wall_seconds = 0.0;
};

// Throws std::invalid_argument for an unusable DIR (a different campaign, a corrupt record
// before the last line, an unwritable path).
CampaignOutcome run_campaign(const CampaignConfig& config, const OptimizerRegistry& registry,
                             const CampaignRunOptions& options, std::ostream& log);

// A short description of the compiler that built quadtune, for provenance.
std::string compiler_description();

}  // namespace quadtune
