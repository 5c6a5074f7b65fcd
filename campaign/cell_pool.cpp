#include "quadtune/campaign/cell_pool.h"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace quadtune {

void CellPool::stop_cells() {
  stop_ = true;
  if (on_stop_) on_stop_();
}

std::exception_ptr CellPool::run(std::size_t threads, std::size_t count, const CellWork& work,
                                 const std::function<void(const CellRecord&)>& on_record,
                                 const std::function<bool()>& poll) {
  std::mutex mutex;  // guards everything below but `next` and `stop_`
  std::condition_variable changed;
  std::deque<CellRecord> finished;  // records not yet handed over
  std::size_t running = threads;    // worker threads not yet finished
  std::exception_ptr first_error;
  std::atomic<std::size_t> next{0};
  auto fail = [&](std::exception_ptr error) {  // with `mutex` held
    if (!first_error) first_error = error;
    stop_cells();
  };

  auto worker = [&] {
    while (!stop_) {
      const std::size_t i = next++;
      if (i >= count) break;
      try {
        std::optional<CellRecord> record = work(i);
        if (record) {
          std::lock_guard<std::mutex> lock(mutex);
          finished.push_back(std::move(*record));
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        fail(std::current_exception());
      }
      changed.notify_one();
    }
    std::lock_guard<std::mutex> lock(mutex);
    --running;
    changed.notify_one();
  };
  std::vector<std::thread> pool;
  for (std::size_t j = 0; j < threads; ++j) pool.emplace_back(worker);

  std::unique_lock<std::mutex> lock(mutex);
  bool handing_over = true;  // until on_record fails (a full disk): then no record more
  for (;;) {
    while (!finished.empty()) {
      const CellRecord record = std::move(finished.front());
      finished.pop_front();
      if (!handing_over) continue;
      lock.unlock();
      try {
        on_record(record);
      } catch (...) {
        lock.lock();
        fail(std::current_exception());
        handing_over = false;
        lock.unlock();
      }
      lock.lock();
    }
    if (running == 0) break;
    const auto ready = [&] { return !finished.empty() || running == 0; };
    if (!poll) {
      changed.wait(lock, ready);
      continue;
    }
    lock.unlock();
    bool stop_now = false;
    try {
      stop_now = poll();
    } catch (...) {
      lock.lock();
      fail(std::current_exception());
      lock.unlock();
    }
    lock.lock();
    if (stop_now && !stop_) stop_cells();
    changed.wait_for(lock, std::chrono::milliseconds(5), ready);
  }
  lock.unlock();
  for (std::thread& t : pool) t.join();
  return first_error;
}

}  // namespace quadtune
