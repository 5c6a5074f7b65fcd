#pragma once

// Lane sharing across cells (`quadtune campaign --lane-sharing on`, docs/design.md section 6).
// Optimizers that ask for one point at a time (nlopt:*, small populations) leave the SIMD lanes of
// the batch objective empty. Here the cells of a campaign submit their points to one evaluator,
// which runs the points of one problem together through the problem's batch objective, `lanes` at a
// time. A point's value does not depend on its lane or its companions (problems/quadrotor_batch.h),
// so every cell's evaluations, history and best point are what they are without sharing.
//
// Cores. The evaluator owns `cores` tokens, and simulation runs only under one, so that `--jobs`
// stays the number of cores simulating however many cells are in flight: the `cores` worker
// threads take one for each batch they run, a cell takes one for each evaluation outside the
// lanes (exact Jacobians, gradients) and, from hold_core() on, for its record's extra
// flights (a cell that holds one lends it to the batches while it waits for its points). First
// come, first served. An optimizer's own arithmetic between evaluations needs no
// token (a token passed from cell to cell would make every cell wait for the one before it to be
// scheduled).
//
// When a batch runs. A full batch (`lanes` points of one problem) as soon as a token is free; a
// partial one when every active cell waits for its points (nothing more can come). Why this
// cannot deadlock: a cell is active from Cell's construction to its destruction (ending or
// failing alike); if every active cell waits for its points, the workers run what is pending; a
// token is held only while simulating, which ends. As a safety net for a cell blocked outside the
// evaluator (on a library's lock held by a cell that waits here), a point pending longer than
// `patience` runs in a partial batch anyway.
//
// External work. A cell whose optimizer waits for work outside its thread (a `python:` cell's
// Python process, optimizers/external_work.h) is not active meanwhile, so that the partial
// batches do not wait for it; at most `cores` such processes are alive at once (a cell waits for
// a slot, inactive, before starting one), since each holds its interpreter and libraries.
//
// Failures. A batch that throws is evaluated again one point at a time, so that each cell gets
// its own point's exception, as it would without sharing. stop() makes every pending and every
// later evaluation throw StopRequested (optimizers/context.h), which ends the cells' runs as
// stopped, as an observer's stop does; the campaign abandons those cells.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "quadtune/optimizers/external_work.h"
#include "quadtune/optimizers/problem.h"

namespace quadtune {

class SharedEvaluator {
 public:
  struct Statistics {
    std::size_t batches = 0;          // batches run
    std::size_t partial_batches = 0;  // of them, with fewer than `lanes` points
    std::size_t points = 0;           // points evaluated in batches
  };

  // `cores` >= 1 tokens and worker threads; `lanes` >= 1 points per batch.
  SharedEvaluator(std::size_t cores, std::size_t lanes,
                  std::chrono::milliseconds patience = std::chrono::milliseconds(500));
  // Precondition: no Cell is alive.
  ~SharedEvaluator();
  SharedEvaluator(const SharedEvaluator&) = delete;
  SharedEvaluator& operator=(const SharedEvaluator&) = delete;

  // One cell in flight, on the thread that constructs it (one at a time per thread); destroying
  // it counts the cell as ended.
  // It is its thread's ExternalWorkHost.
  class Cell : public ExternalWorkHost {
   public:
    explicit Cell(SharedEvaluator& evaluator);
    ~Cell();
    Cell(const Cell&) = delete;
    Cell& operator=(const Cell&) = delete;
    // Waits for a core token and keeps it to the end of the cell: for simulation that is not an
    // evaluation, such as the generalisation flights of the cell's record.
    void hold_core();

    // What this cell's points cost in the shared lanes so far: how many were evaluated, their
    // share of the batches' CPU time (each batch's thread CPU time split evenly over its points),
    // and the wall time the cell's thread waited in evaluate() for them (its batches' flying
    // included, and the wait for other cells' points to fill them).
    struct LaneUsage {
      std::size_t points = 0;
      double batch_cpu_s = 0.0;
      double wait_s = 0.0;
    };
    LaneUsage lane_usage() const;

    void enter_external_work() override;
    void leave_external_work() override;
    // Throws StopRequested once the evaluator is stopped.
    void acquire_external_process() override;
    void release_external_process() override;
    bool stop_requested() const override;  // once the evaluator is stopped

   private:
    SharedEvaluator& evaluator_;
    SharedEvaluator* previous_;
    bool holds_core_ = false;
    friend class SharedEvaluator;  // which adds to usage_
    LaneUsage usage_;              // under the evaluator's mutex
    ScopedExternalWorkHost host_{this};
  };

  // `problem` with its objective, batch objective, residuals and batch residuals evaluated here,
  // together with the points of every other problem shared under the same `key` (the same
  // problem with the same settings; the first one shared under a key evaluates them all): a
  // batch whose points include one that wants residuals runs the batch residuals (its other
  // points' objectives are the same bits). Its other evaluations (Jacobian, gradient) run each
  // under a core token. From a Cell's thread they share; from any other
  // thread they evaluate directly.
  Problem share(const std::string& key, const Problem& problem);
  // The same for points whose cells can wait (a record's extra flights, one point per cell): a
  // partial batch of them runs only when nothing else could (every active cell waits, no batch is
  // running and no other points are pending) or after kDeferredPatience patiences, so that they
  // fill the lanes. A generalisation flight of 70 s alone in 8 lanes costs as much as 8 of them.
  Problem share_deferred(const std::string& key, const Problem& problem);
  static constexpr int kDeferredPatience = 20;

  // Runs `compute` under a core token, from a thread that has no Cell: for a cell whose problem
  // is not shared (campaign/tuning_run.h, shares_lanes), so that it still counts against `cores`
  // without being an active cell that the partial batches would wait for.
  void run_on_core(const std::function<void()>& compute);

  // From now on every pending and every new evaluation throws StopRequested.
  void stop();

  Statistics statistics() const;

 private:
  struct Waiter;
  struct Request;
  struct Pending;
  struct Group;
  struct Batch;
  struct CoreToken;

  // With mutex_ held where `lock` is passed or the name says so.
  void evaluate(Group& group, const PointSet& points, std::span<double> values);
  void evaluate_residuals(Group& group, const PointSet& points,
                          std::span<const ResidualTarget> targets,
                          std::span<ResidualOutcome> outcomes);
  void submit(Group& group, Request& request);  // waits until its points are done
  template <class Compute>
  auto with_core(Compute&& compute);  // compute() under a core token, on a cell's thread
  void work();
  std::size_t batches_ready(std::chrono::steady_clock::time_point now) const;
  bool take_batch(Batch& batch, std::chrono::steady_clock::time_point now);
  // Whether `group`'s pending points may run in a partial batch now, and when they may at the
  // latest (their patience out).
  bool partial_may_run(const Group& group, std::chrono::steady_clock::time_point now) const;
  std::chrono::steady_clock::time_point overdue_at(const Group& group) const;
  Problem share_group(const std::string& key, const Problem& problem, bool deferred);
  static void run(Batch& batch);  // without mutex_
  void finish(Batch& batch);
  void complete(Request& request);
  void acquire_core(std::unique_lock<std::mutex>& lock);
  void release_core();

  const std::size_t lanes_;
  const std::chrono::milliseconds patience_;
  mutable std::mutex mutex_;
  std::condition_variable work_changed_;  // for the workers
  std::size_t free_cores_;
  std::size_t free_processes_;  // external processes that may start (Cell::acquire_...)
  std::condition_variable process_freed_;
  std::deque<Waiter*> core_waiters_;  // first come, first served
  std::size_t active_cells_ = 0;
  std::size_t waiting_cells_ = 0;  // active cells with points not yet done
  std::size_t pending_points_ = 0;
  std::size_t seeking_workers_ = 0;  // workers waiting for a token to run a batch
  std::size_t running_batches_ = 0;  // taken and not yet finished
  std::uint64_t next_sequence_ = 0;
  std::map<std::string, std::unique_ptr<Group>> groups_;
  bool stopped_ = false;
  bool shutting_down_ = false;
  Statistics statistics_;
  std::vector<std::thread> workers_;
};

}  // namespace quadtune
