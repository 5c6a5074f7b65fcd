#pragma once

// The lane bookkeeping of the batched drivers (run_refilling_batch, plant/batch_simulator.h;
// run_refilling_flight_batch, plant/flight_batch_simulator.h): which candidate each SIMD lane
// holds, the next candidate to load, finishing a lane, and when all are done. The drivers keep
// the arithmetic (states, sums, references and clocks); this holds no number of a flight.

#include <array>
#include <cstddef>
#include <type_traits>

#include "quadtune/plant/lanes.h"

namespace quadtune {

// only(lane): the mask that is true in lane `lane` alone.
template <class Batch>
class LaneMask {
 public:
  LaneMask()
      : number_(batch_of_lanes<Batch>([](std::size_t lane) { return static_cast<double>(lane); })) {
  }
  auto operator()(std::size_t lane) const { return number_ == Batch(static_cast<double>(lane)); }

 private:
  Batch number_;
};

// What a batched driver tells a sample recorder after each step: which lanes' samples count
// (those a candidate flies, past its node 0), and each such lane's candidate and node n (the
// sample at t_n, n = 1..K, as run_simulation records it). The recorder gets it with the step's
// evaluation, whose values are batches: lane l's value is its candidate's.
template <std::size_t kLanes>
struct LaneSamples {
  std::array<bool, kLanes> counted{};
  std::array<std::size_t, kLanes> candidate{};
  std::array<long, kLanes> node{};
};

// The recorder of the batched drivers that records nothing (and costs nothing).
struct NoLaneRecorder {
  template <class... Args>
  void operator()(const Args&...) const {}
};

template <class Record>
constexpr bool records_lanes = !std::is_same_v<std::decay_t<Record>, NoLaneRecorder>;

// Candidates 0..count-1 through the Batch::size lanes, in order: a lane loaded with a candidate
// runs once started, and is free again when its candidate finishes (diverged or at its last
// node). `load(lane, candidate)` is the driver's: it puts a candidate into a lane.
template <class Batch>
class LaneScheduler {
 public:
  using Mask = typename Batch::batch_bool_type;
  static constexpr std::size_t kLanes = Batch::size;

  explicit LaneScheduler(std::size_t count) : count_(count) {}

  auto only(std::size_t lane) const { return only_(lane); }
  const Mask& running() const { return running_; }
  std::size_t candidate(std::size_t lane) const { return candidate_[lane]; }
  bool pending() const { return next_ < count_; }
  // No lane has a candidate and none is pending.
  bool done() const { return none(running_) && next_ == count_; }

  // Loads the next pending candidate, if any, into `lane`; true if it did. The lane runs once
  // start() includes it.
  template <class Load>
  bool load_next(std::size_t lane, Load& load) {
    if (next_ == count_) return false;
    load(lane, next_);
    candidate_[lane] = next_++;
    return true;
  }
  // The lanes not running take the next pending candidates, in lane order, and run: those lanes.
  template <class Load>
  Mask fill_idle(Load& load) {
    Mask started(false);
    for (std::size_t lane = 0; lane < kLanes && next_ < count_; ++lane)
      if (!running_.get(lane) && load_next(lane, load)) started = started | only(lane);
    start(started);
    return started;
  }
  void start(const Mask& lanes) { running_ = running_ | lanes; }
  // The lane's candidate is done, and the lane free: that candidate.
  std::size_t finish(std::size_t lane) {
    running_ = running_ & !only(lane);
    return candidate_[lane];
  }

  // For a recorder: the `counted` lanes, each lane's candidate, and its node node_of(lane).
  template <class NodeOf>
  LaneSamples<kLanes> samples(const Mask& counted, NodeOf&& node_of) const {
    LaneSamples<kLanes> samples;
    for (std::size_t lane = 0; lane < kLanes; ++lane) {
      samples.counted[lane] = counted.get(lane);
      samples.candidate[lane] = candidate_[lane];
      samples.node[lane] = node_of(lane);
    }
    return samples;
  }

 private:
  std::size_t count_;
  std::size_t next_ = 0;  // the next pending candidate
  std::array<std::size_t, kLanes> candidate_{};
  Mask running_ = Mask(false);
  LaneMask<Batch> only_;
};

}  // namespace quadtune
