#pragma once

// The built-in observers (docs/design.md section 3): a progress bar, a stop at a target value, a
// time limit and a trace recorder.

#include <cstddef>
#include <cstdio>
#include <vector>

#include "quadtune/optimizers/observer.h"

namespace quadtune {

// Draws a progress bar on stderr, only when stderr is a terminal; otherwise does nothing.
class ProgressBar : public Observer {
 public:
  explicit ProgressBar(std::FILE* stream = stderr);
  void on_begin(const RunInfo& info) override;
  bool on_evaluation(std::span<const double> x, double f, const Progress& progress) override;
  void on_end(const Summary& summary) override;

 private:
  void draw(const Progress& progress);
  std::FILE* stream_;
  bool enabled_;
  std::size_t last_drawn_ = 0;
  double last_time_ = -1.0;
};

// Stops the run once the best value is at or below a target.
class TargetObserver : public Observer {
 public:
  explicit TargetObserver(double target) : target_(target) {}
  bool on_evaluation(std::span<const double>, double f, const Progress&) override {
    return f <= target_;
  }

 private:
  double target_;
};

// Stops the run once it has run for a number of seconds.
class TimeLimitObserver : public Observer {
 public:
  explicit TimeLimitObserver(double seconds) : seconds_(seconds) {}
  bool on_evaluation(std::span<const double>, double, const Progress& p) override {
    return p.elapsed_seconds >= seconds_;
  }

 private:
  double seconds_;
};

// Records every evaluation's value and, per generation, the best so far.
class TraceRecorder : public Observer {
 public:
  struct Generation {
    std::size_t evaluations;
    double best_f;
  };
  void on_begin(const RunInfo&) override {
    values_.clear();
    generations_.clear();
  }
  bool on_evaluation(std::span<const double>, double f, const Progress&) override {
    values_.push_back(f);
    return false;
  }
  bool on_generation(const Progress& p) override {
    generations_.push_back({p.evaluations, p.best_f});
    return false;
  }
  const std::vector<double>& values() const { return values_; }
  const std::vector<Generation>& generations() const { return generations_; }

 private:
  std::vector<double> values_;
  std::vector<Generation> generations_;
};

}  // namespace quadtune
