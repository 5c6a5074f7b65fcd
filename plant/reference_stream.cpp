#include "quadtune/plant/reference_stream.h"

#include <algorithm>

#include "quadtune/plant/reference_table.h"

namespace quadtune {

ReferenceStream::ReferenceStream(const Trajectory& trajectory, const PrefilterSettings& filter,
                                 double dt)
    : steps_(step_count(trajectory.duration(), dt)),
      dt_(dt),
      duration_(trajectory.duration()),
      integration_(trajectory, filter, dt) {
  require_table_memory(steps_);  // the dt's that a table refuses (plant/reference_table.h)
  integration_.node(0, window_[0], raw_nodes_[0]);
  fill_window();
}

void ReferenceStream::fill_window() const {
  const long count = std::min(kWindowSteps, steps_ - first_);
  for (long k = 0; k < count; ++k) {
    FilteredReference* step = &window_[static_cast<std::size_t>(4 * k)];
    integration_.step(first_ + k, step + 1);
    integration_.node(first_ + k + 1, step[4], raw_nodes_[static_cast<std::size_t>(k + 1)]);
  }
}

void ReferenceStream::move_to(long n) const {
  if (n < first_) {  // a read behind the window: integrate again from t = 0
    integration_.restart();
    first_ = 0;
    integration_.node(0, window_[0], raw_nodes_[0]);
    fill_window();
  }
  // The last node of a window is the first of the next one.
  while (n >= first_ + kWindowSteps && first_ + kWindowSteps < steps_) {
    first_ += kWindowSteps;
    window_[0] = window_[4 * kWindowSteps];
    raw_nodes_[0] = raw_nodes_[kWindowSteps];
    fill_window();
  }
}

}  // namespace quadtune
