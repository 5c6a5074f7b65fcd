#pragma once

// A process's memory of results that are a deterministic function of their key (a held-out test
// of the same gains under the same settings: problems/held_out.cpp; a record's generalisation
// scores: campaign/tuning_run.cpp). Many cells of a campaign end on the same gains, bit for bit:
// on loop:altitude and loop:yaw most optimizers stop at the box's corner [40, 0, 20]
// (docs/benchmarks.md). Thread-safe; a result is computed outside the lock, so that other cells
// go on meanwhile (two cells that ask at once may both compute it, and get the same result).

#include <cstddef>
#include <cstring>
#include <map>
#include <mutex>
#include <span>
#include <string>
#include <utility>

namespace quadtune {

// `prefix` followed by the bits of `values`: -0.0 and 0.0 differ, NaN payloads too, so that two
// keys are equal only where the values are the same doubles.
inline std::string bits_key(std::string prefix, std::span<const double> values) {
  const std::size_t at = prefix.size();
  prefix.resize(at + values.size_bytes());
  if (!values.empty()) std::memcpy(prefix.data() + at, values.data(), values.size_bytes());
  return prefix;
}

template <class Value>
class Remembered {
 public:
  // At most `capacity` results are kept (the first ones); later ones are computed every time.
  explicit Remembered(std::size_t capacity) : capacity_(capacity) {}

  // The result kept under `key`, or compute()'s, kept.
  template <class Compute>
  Value get(std::string key, Compute&& compute) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (const auto it = results_.find(key); it != results_.end()) return it->second;
    }
    Value value = compute();  // unlocked; an exception keeps nothing
    std::lock_guard<std::mutex> lock(mutex_);
    if (results_.size() < capacity_) results_.emplace(std::move(key), value);
    return value;
  }

 private:
  std::size_t capacity_;
  std::mutex mutex_;
  std::map<std::string, Value> results_;
};

}  // namespace quadtune
