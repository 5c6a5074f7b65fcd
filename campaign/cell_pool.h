#pragma once

#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <optional>
#include <string>

namespace quadtune {

// A finished cell's record (one JSON line) and its evaluation count.
struct CellRecord {
  std::string record;
  std::size_t evaluations = 0;
};

// Runs cell `index`: its record, or nothing if the cell was abandoned (stopped in the middle, to
// run again on resume). It may throw: the pool keeps the first error and stops.
using CellWork = std::function<std::optional<CellRecord>(std::size_t index)>;

// Worker threads that take cells 0, 1, ... in order from one counter, and a calling thread that
// hands their records over, so that the handler and the poll never run concurrently (MPI needs
// only MPI_THREAD_FUNNELED). Once stopped, no new cell starts.
class CellPool {
 public:
  // `on_stop` (if given) runs with every stop, after the flag is set: what else must stop with the
  // cells (the shared lanes, whose waiting cells stop at once).
  explicit CellPool(std::function<void()> on_stop = {}) : on_stop_(std::move(on_stop)) {}

  // Set once the cells are to stop; a cell's work passes it on to its optimizer.
  const std::atomic<bool>& stop_flag() const { return stop_; }

  // Runs cells 0..count-1 on `threads` threads, hands every record to `on_record` on the calling
  // thread and, while it waits, calls `poll` (if given) every few milliseconds; `poll` returning
  // true stops the cells. The first error, of a cell, of on_record or of poll, also stops them and
  // is returned (nullptr if none); after a cell's error the records already finished are still
  // handed over, after an error of on_record none is. Returns once every thread is joined.
  std::exception_ptr run(std::size_t threads, std::size_t count, const CellWork& work,
                         const std::function<void(const CellRecord&)>& on_record,
                         const std::function<bool()>& poll);

 private:
  void stop_cells();

  std::function<void()> on_stop_;
  std::atomic<bool> stop_{false};
};

}  // namespace quadtune
