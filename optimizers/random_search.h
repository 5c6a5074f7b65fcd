#pragma once

// `random`: uniform sampling in the box, in batches. The floor that every other optimizer must
// beat, on single- and on multi-objective problems (there its front is the non-dominated set of
// the samples). Bounds: samples are drawn inside the box, so none is ever violated.

#include <cstddef>
#include <string>

#include "quadtune/optimizers/optimizer.h"

namespace quadtune {

struct RandomSearchOptions {
  // Points drawn and evaluated together; it changes only how the batch objective is fed, not
  // which points are drawn.
  std::size_t batch_size = 50;

  template <class Visitor>
  void visit(Visitor& v) {
    v("batch_size", batch_size, "points evaluated per batch");
  }
  std::string validate() const { return batch_size >= 1 ? "" : "batch_size must be at least 1"; }
};

class RandomSearch {
 public:
  static constexpr const char* kName = "random";
  static constexpr const char* kDescription = "uniform random sampling in the box (the floor)";
  using Options = RandomSearchOptions;

  explicit RandomSearch(const Options& options) : options_(options) {}
  const Options& options() const { return options_; }
  Outcome run(Context& context) const;
  Outcome run(MultiObjectiveContext& context) const;

 private:
  Options options_;
};

}  // namespace quadtune
