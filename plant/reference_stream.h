#pragma once

// The filtered references of one flight, computed as it advances: the same values as the
// ReferenceTable (plant/reference_table.h), bit for bit, from the same PrefilterIntegration, but
// only a window of kWindowSteps steps is held at a time, recomputed in place when the flight
// moves past it. A single flight flown once (`quadtune simulate`, the report's figures, the
// generalisation scores) so neither builds nor faults in a table of 4 K stages (20 MB for
// `square`): the window stays in the L1 cache, and the 20 filter states are integrated once per
// step, beside the 18 closed-loop states, as in the 38-state ODE of docs/model.md section 5.
//
// It reads like a ReferenceTable (steps, dt, at, node, raw_at_node), for TableIntegrator and
// FlightStepper. Reading it changes its window, so one stream serves one flight on one thread;
// a read before the window restarts the integration from t = 0 (correct, only slower).

#include <array>
#include <cstddef>

#include "quadtune/plant/prefilter_integration.h"
#include "quadtune/plant/trajectory.h"

namespace quadtune {

class ReferenceStream {
 public:
  // 4 x 64 + 1 stages of 64 bytes: 16 KiB, with the raw nodes 18 KiB.
  static constexpr long kWindowSteps = 64;

  // Throws std::invalid_argument as ReferenceTable does for a dt that does not divide T.
  ReferenceStream(const Trajectory& trajectory, const PrefilterSettings& filter, double dt);
  ReferenceStream(const ReferenceStream&) = delete;
  ReferenceStream& operator=(const ReferenceStream&) = delete;

  long steps() const { return steps_; }  // K = T / dt
  double dt() const { return dt_; }
  double duration() const { return duration_; }

  // The reference at stage `stage` (Rk4Stage) of step n, 0 <= n < steps(); node(steps()) is the
  // final state. The returned reference stays valid until a read past the window's end.
  const FilteredReference& at(long step, int stage) const {
    const long index = 4 * (step - first_) + stage;
    if (index < 0 || index > 4 * kWindowSteps) [[unlikely]]
      move_to(step);
    return window_[static_cast<std::size_t>(4 * (step - first_) + stage)];
  }
  const FilteredReference& node(long n) const { return at(n, 0); }

  // The raw (unfiltered) reference at node n, for recording.
  RawReference raw_at_node(long n) const {
    (void)node(n);
    return raw_nodes_[static_cast<std::size_t>(n - first_)];
  }

 private:
  // Moves the window forward (or restarts it) until step n lies in it.
  void move_to(long n) const;
  // Integrates the window that starts at node first_ (already in window_[0]).
  void fill_window() const;

  long steps_;
  double dt_;
  double duration_;
  mutable PrefilterIntegration integration_;
  mutable long first_ = 0;  // the window holds steps first_ .. first_ + kWindowSteps - 1
  mutable std::array<FilteredReference, 4 * kWindowSteps + 1> window_;
  mutable std::array<RawReference, kWindowSteps + 1> raw_nodes_;
};

}  // namespace quadtune
