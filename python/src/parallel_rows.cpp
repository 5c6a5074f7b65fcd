#include "parallel_rows.h"

#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

#include "quadtune/problems/quadrotor_batch.h"

namespace quadtune::python {

void evaluate_rows(const Problem& problem, const PointSet& points, std::span<double> values,
                   std::size_t threads) {
  const std::size_t count = points.size(), dimension = points.dimension;
  const std::size_t lanes = batch_lane_count();
  const std::size_t lane_groups = (count + lanes - 1) / lanes;
  threads = std::max<std::size_t>(1, std::min(threads, lane_groups));
  if (threads == 1) return evaluate_batch(problem, points, values);
  const std::size_t part = (lane_groups + threads - 1) / threads * lanes;  // rows per thread
  std::vector<std::exception_ptr> errors(threads);
  std::vector<std::thread> workers;
  for (std::size_t t = 0; t < threads; ++t) {
    const std::size_t first = std::min(count, t * part), last = std::min(count, first + part);
    if (first == last) break;
    workers.emplace_back([&, t, first, last] {
      try {
        evaluate_batch(
            problem,
            PointSet{points.coordinates.subspan(first * dimension, (last - first) * dimension),
                     dimension},
            values.subspan(first, last - first));
      } catch (...) {
        errors[t] = std::current_exception();
      }
    });
  }
  for (std::thread& w : workers) w.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace quadtune::python
