#pragma once

// The prefilter of docs/model.md section 3 integrated on its own with RK4 (section 5), one step at
// a time: the filtered references at every RK4 stage, in order. It is the one computation behind
// both the shared ReferenceTable (every stage of a scenario, stored) and the ReferenceStream of a
// single flight (a short window of stages, recomputed as the flight advances), so the two hand the
// controller the same values, bit for bit.

#include <array>

#include "quadtune/plant/prefilter.h"
#include "quadtune/plant/trajectory.h"

namespace quadtune {

// What the controller sees of one channel set: the filtered x, y, z, psi references (q_5) and
// their derivatives (q_5').
struct FilteredReference {
  double value[kReferenceChannels];
  double rate[kReferenceChannels];
};

// The prefilter's state at one instant: its filtered output and the raw reference feeding it.
FilteredReference filtered_reference_of(const PrefilterSettings& filter, const double* q);

class PrefilterIntegration {
 public:
  // All filter states start at 0.
  PrefilterIntegration(const Trajectory& trajectory, const PrefilterSettings& filter, double dt);

  // Back to t = 0, every filter state 0.
  void restart() { q_.fill(0.0); }

  // Node n: its filtered reference (stage kStageStart of step n) into `node` and the raw reference
  // into `raw`. Called for n = 0, then after each step(n - 1).
  void node(long n, FilteredReference& node, RawReference& raw);
  // Step n from node n: the filtered references at stages kStageHalfA, kStageHalfB and kStageEnd
  // into stages[0..2]; the state becomes node n + 1's.
  void step(long n, FilteredReference* stages);

 private:
  using FilterState = std::array<double, kPrefilterStateSize>;

  Trajectory trajectory_;
  PrefilterSettings filter_;
  double dt_;
  FilterState q_{};  // the filter state at the current node
  FilterState k1_;   // its derivative, which starts the next step
};

}  // namespace quadtune
