#include "quadtune/optimizers/evaluation_memory.h"

#include <vector>

#include "quadtune/util/remembered.h"

namespace quadtune {

EvaluationMemory::EvaluationMemory(std::size_t capacity) : capacity_(capacity) {}

// The point's bits (util/remembered.h): -0.0 and 0.0 are two points here, which can only cost a
// flight, never give a wrong value.
std::string EvaluationMemory::key_of(std::span<const double> x) {
  return bits_key({}, x);
}

EvaluationMemory::Repeats EvaluationMemory::repeats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return repeats_;
}

Problem EvaluationMemory::remembering(Problem problem) {
  if (problem.objective) {
    problem.objective = [this, evaluate = problem.objective](std::span<const double> x) {
      std::string key = key_of(x);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (const auto it = values_.find(key); it != values_.end()) {
          ++repeats_.objective;
          return it->second;
        }
      }
      const double f = evaluate(x);  // unlocked: a flight; an exception keeps nothing
      std::lock_guard<std::mutex> lock(mutex_);
      if (values_.size() < capacity_) values_.emplace(std::move(key), f);
      return f;
    };
  }
  if (problem.batch_objective) {
    problem.batch_objective = [this, evaluate = problem.batch_objective](const PointSet& points,
                                                                         std::span<double> values) {
      batch(evaluate, points, values);
    };
  }
  return problem;
}

// The points this memory holds are answered from it, and so is a point that repeats an earlier
// point of the same batch; the others are evaluated as one batch, in their order.
void EvaluationMemory::batch(const Problem::BatchObjective& evaluate, const PointSet& points,
                             std::span<double> values) {
  const std::size_t count = points.size();
  std::vector<std::string> keys(count);
  // For each point: the index of its value in the batch of fresh points (kRemembered: values[i]
  // is already set from memory).
  constexpr std::size_t kRemembered = static_cast<std::size_t>(-1);
  std::vector<std::size_t> source(count, kRemembered);
  std::vector<double> fresh_coordinates;
  std::unordered_map<std::string, std::size_t> fresh_index;  // key -> index into the fresh batch
  std::size_t repeated_in_batch = 0;                         // counted once the batch is evaluated
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = 0; i < count; ++i) {
      keys[i] = key_of(points[i]);
      if (const auto it = values_.find(keys[i]); it != values_.end()) {
        values[i] = it->second;
        ++repeats_.batch_points;
        continue;
      }
      const auto [it, added] = fresh_index.emplace(keys[i], fresh_index.size());
      source[i] = it->second;
      if (added)
        fresh_coordinates.insert(fresh_coordinates.end(), points[i].begin(), points[i].end());
      else
        ++repeated_in_batch;
    }
  }
  if (fresh_index.empty()) return;
  std::vector<double> fresh_values(fresh_index.size());
  evaluate(PointSet{fresh_coordinates, points.dimension}, fresh_values);
  std::lock_guard<std::mutex> lock(mutex_);
  repeats_.batch_points += repeated_in_batch;
  for (std::size_t i = 0; i < count; ++i) {
    if (source[i] == kRemembered) continue;
    values[i] = fresh_values[source[i]];
    if (values_.size() < capacity_) values_.emplace(std::move(keys[i]), values[i]);
  }
}

}  // namespace quadtune
