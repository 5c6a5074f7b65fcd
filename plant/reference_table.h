#pragma once

// The filtered references at every RK4 stage of a scenario, computed once and shared.
//
// The closed loop of docs/model.md section 5 is block-triangular: the 20 prefilter states see only
// the raw references, never the plant. So RK4 on the filter alone yields exactly the filtered
// references that the 38-state integration would feed the controller, and every candidate and
// every evaluation can share them (docs/design.md section 5.2). Each evaluation then integrates 18
// states, not 38. A single flight flown once needs no table: plant/reference_stream.h computes
// the same values a window at a time.

#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "quadtune/plant/lanes.h"
#include "quadtune/plant/prefilter.h"
#include "quadtune/plant/prefilter_integration.h"
#include "quadtune/plant/trajectory.h"

namespace quadtune {

class ReferenceTable {
 public:
  // Integrates the prefilter over `trajectory` with RK4 at step dt (docs/model.md sections 3 and
  // 5).
  ReferenceTable(const Trajectory& trajectory, const PrefilterSettings& filter, double dt);

  long steps() const { return steps_; }  // K = T / dt
  double dt() const { return dt_; }
  double duration() const { return duration_; }

  // The reference at stage `stage` (Rk4Stage) of step n, 0 <= n < steps(). Stage kStageStart of
  // step n is node n; node(steps()) is the final state.
  const FilteredReference& at(long step, int stage) const {
    return entries_[static_cast<std::size_t>(4 * step + stage)];
  }
  const FilteredReference& node(long n) const { return at(n, 0); }

  // The raw (unfiltered) reference at node n, for recording.
  RawReference raw_at_node(long n) const { return raw_nodes_[static_cast<std::size_t>(n)]; }

 private:
  long steps_;
  double dt_;
  double duration_;
  std::vector<FilteredReference> entries_;  // 4 per step, then the final node
  std::vector<RawReference> raw_nodes_;
};

// The number of RK4 steps of length dt that cover T seconds; throws std::invalid_argument unless
// dt > 0 and finite and T/dt is a whole number of steps (to 1e-9).
long step_count(double duration, double dt);

// Throws std::invalid_argument, naming `what`, when `bytes` exceed this machine's physical
// memory: a dt so small that a run's tables cannot fit is bad input, refused before allocating.
void require_memory(double bytes, const char* what);

// The filtered references of each lane's own step (lanes of a refilled batch run at different
// steps): what ClosedLoop::derivative reads of a FilteredReference, one value per lane.
template <class Batch>
struct LaneReference {
  Batch value[kReferenceChannels];
  Batch rate[kReferenceChannels];
};

// The references at stage `stage` of each lane's step. A step outside the table is a driver's
// fault (a lane's clock not kept), refused rather than read.
template <class Batch, std::size_t kLanes>
LaneReference<Batch> lane_reference(const ReferenceTable& table,
                                    const std::array<long, kLanes>& step, int stage) {
  static_assert(kLanes == Batch::size);
  std::array<const FilteredReference*, kLanes> at;
  for (std::size_t lane = 0; lane < kLanes; ++lane) {
    if (step[lane] < 0 || step[lane] > table.steps() || (step[lane] == table.steps() && stage != 0))
      throw std::logic_error("a lane's step lies outside the reference table");
    at[lane] = &table.at(step[lane], stage);
  }
  LaneReference<Batch> out;
  for (int c = 0; c < kReferenceChannels; ++c) {
    out.value[c] = batch_of_lanes<Batch>([&](std::size_t lane) { return at[lane]->value[c]; });
    out.rate[c] = batch_of_lanes<Batch>([&](std::size_t lane) { return at[lane]->rate[c]; });
  }
  return out;
}

// require_memory for the table of a scenario of `steps` steps. ReferenceStream refuses the same
// steps, although it holds one window: a flight that long would take days (docs/guarantees.md).
void require_table_memory(long steps);

}  // namespace quadtune
