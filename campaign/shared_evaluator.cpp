#include "quadtune/campaign/shared_evaluator.h"

#include <algorithm>
#include <utility>

#include "quadtune/optimizers/context.h"
#include "quadtune/util/thread_cpu.h"

namespace quadtune {
namespace {

// The evaluator whose Cell lives on this thread, if any, and whether that cell holds a core.
thread_local SharedEvaluator* current_evaluator = nullptr;
thread_local bool current_holds_core = false;
thread_local SharedEvaluator::Cell* current_cell = nullptr;

}  // namespace

// A thread waiting for a core token.
struct SharedEvaluator::Waiter {
  std::condition_variable changed;
  bool granted = false;
};

// One evaluate() call: its points, where their values go (their objectives, or with residuals
// their residuals' targets and outcomes), and how many are not done yet.
struct SharedEvaluator::Request {
  std::condition_variable changed;
  PointSet points;
  std::span<double> values;                 // without residuals
  std::span<const ResidualTarget> targets;  // with residuals
  std::span<ResidualOutcome> outcomes;      // with residuals
  std::size_t remaining = 0;
  SharedEvaluator::Cell* owner = nullptr;  // the submitting thread's cell, if any
  bool done = false;
  std::exception_ptr error;  // the first point's failure, or the stop
};

// A point waiting for a batch: request->points[index], submitted as the sequence-th point.
struct SharedEvaluator::Pending {
  Request* request = nullptr;
  std::size_t index = 0;
  std::uint64_t sequence = 0;
  std::chrono::steady_clock::time_point since;
};

// The points of one key, and the problem that evaluates them.
struct SharedEvaluator::Group {
  Problem problem;
  std::deque<Pending> pending;
  bool deferred = false;  // share_deferred
};

// Points taken for one run of the batch objective, or of the batch residuals when one of them
// asks for residuals (the others' objectives are the same bits either way).
struct SharedEvaluator::Batch {
  const Group* group = nullptr;
  std::vector<Pending> points;
  std::vector<double> coordinates;
  std::vector<double> values;
  bool residuals = false;
  std::vector<ResidualTarget> targets;  // with residuals: each point's, or none
  std::vector<ResidualOutcome> outcomes;
  std::vector<std::exception_ptr> errors;  // per point, when the batch failed
  double cpu_s = 0.0;                      // the thread CPU time run() took
};

// Holds a core token for its lifetime.
struct SharedEvaluator::CoreToken {
  explicit CoreToken(SharedEvaluator& evaluator) : evaluator(evaluator) {
    std::unique_lock<std::mutex> lock(evaluator.mutex_);
    evaluator.acquire_core(lock);
  }
  ~CoreToken() {
    std::lock_guard<std::mutex> lock(evaluator.mutex_);
    evaluator.release_core();
  }
  CoreToken(const CoreToken&) = delete;
  CoreToken& operator=(const CoreToken&) = delete;
  SharedEvaluator& evaluator;
};

template <class Compute>
auto SharedEvaluator::with_core(Compute&& compute) {
  if (current_evaluator != this || current_holds_core) return compute();
  const CoreToken token(*this);
  return compute();
}

SharedEvaluator::SharedEvaluator(std::size_t cores, std::size_t lanes,
                                 std::chrono::milliseconds patience)
    : lanes_(std::max<std::size_t>(1, lanes)),
      patience_(patience),
      free_cores_(std::max<std::size_t>(1, cores)),
      free_processes_(free_cores_) {
  for (std::size_t i = 0; i < free_cores_; ++i) workers_.emplace_back([this] { work(); });
}

SharedEvaluator::~SharedEvaluator() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    shutting_down_ = true;
  }
  work_changed_.notify_all();
  for (std::thread& t : workers_) t.join();
}

SharedEvaluator::Cell::Cell(SharedEvaluator& evaluator)
    : evaluator_(evaluator), previous_(current_evaluator) {
  std::lock_guard<std::mutex> lock(evaluator_.mutex_);
  ++evaluator_.active_cells_;
  current_evaluator = &evaluator_;
  current_cell = this;
}

SharedEvaluator::Cell::LaneUsage SharedEvaluator::Cell::lane_usage() const {
  std::lock_guard<std::mutex> lock(evaluator_.mutex_);
  return usage_;
}

SharedEvaluator::Cell::~Cell() {
  current_evaluator = previous_;
  current_holds_core = false;
  current_cell = nullptr;
  {
    std::lock_guard<std::mutex> lock(evaluator_.mutex_);
    --evaluator_.active_cells_;
    if (holds_core_) evaluator_.release_core();
  }
  // One cell fewer may leave every remaining one waiting: a partial batch may run now.
  evaluator_.work_changed_.notify_all();
}

void SharedEvaluator::Cell::hold_core() {
  if (holds_core_) return;
  std::unique_lock<std::mutex> lock(evaluator_.mutex_);
  evaluator_.acquire_core(lock);
  holds_core_ = true;
  current_holds_core = true;
}

void SharedEvaluator::Cell::enter_external_work() {
  {
    std::lock_guard<std::mutex> lock(evaluator_.mutex_);
    --evaluator_.active_cells_;
  }
  // As when a cell ends: every remaining one may be waiting now.
  evaluator_.work_changed_.notify_all();
}

void SharedEvaluator::Cell::leave_external_work() {
  std::lock_guard<std::mutex> lock(evaluator_.mutex_);
  ++evaluator_.active_cells_;
}

void SharedEvaluator::Cell::acquire_external_process() {
  std::unique_lock<std::mutex> lock(evaluator_.mutex_);
  evaluator_.process_freed_.wait(
      lock, [&] { return evaluator_.free_processes_ > 0 || evaluator_.stopped_; });
  if (evaluator_.stopped_) throw StopRequested{};
  --evaluator_.free_processes_;
}

void SharedEvaluator::Cell::release_external_process() {
  {
    std::lock_guard<std::mutex> lock(evaluator_.mutex_);
    ++evaluator_.free_processes_;
  }
  evaluator_.process_freed_.notify_one();
}

bool SharedEvaluator::Cell::stop_requested() const {
  std::lock_guard<std::mutex> lock(evaluator_.mutex_);
  return evaluator_.stopped_;
}

void SharedEvaluator::run_on_core(const std::function<void()>& compute) {
  const CoreToken token(*this);
  compute();
}

Problem SharedEvaluator::share(const std::string& key, const Problem& problem) {
  return share_group(key, problem, false);
}

Problem SharedEvaluator::share_deferred(const std::string& key, const Problem& problem) {
  return share_group(key, problem, true);
}

Problem SharedEvaluator::share_group(const std::string& key, const Problem& problem,
                                     bool deferred) {
  Group* group = nullptr;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::unique_ptr<Group>& slot = groups_[key];
    if (!slot) slot = std::make_unique<Group>(Group{problem, {}, deferred});
    group = slot.get();
  }
  Problem shared = problem;
  shared.lanes = 1;  // the other cells' points fill them
  shared.objective = [this, group](std::span<const double> x) {
    double value = 0.0;
    evaluate(*group, PointSet{x, x.size()}, std::span<double>(&value, 1));
    return value;
  };
  shared.batch_objective = [this, group](const PointSet& points, std::span<double> values) {
    evaluate(*group, points, values);
  };
  if (problem.residuals) {
    shared.residuals = [this, group](std::span<const double> x, std::span<double> r, double& f) {
      const ResidualTarget target{r.data(), 1};
      ResidualOutcome outcome;
      evaluate_residuals(*group, PointSet{x, x.size()}, {&target, 1}, {&outcome, 1});
      f = outcome.objective;
      return outcome.valid;
    };
    shared.batch_residuals = [this, group](const PointSet& points,
                                           std::span<const ResidualTarget> targets,
                                           std::span<ResidualOutcome> outcomes) {
      evaluate_residuals(*group, points, targets, outcomes);
    };
  }
  if (problem.residual_jacobian)
    shared.residual_jacobian = [this, inner = problem.residual_jacobian](
                                   std::span<const double> x, std::span<double> r,
                                   std::span<double> jacobian, double& f) {
      return with_core([&] { return inner(x, r, jacobian, f); });
    };
  if (problem.gradient)
    shared.gradient = [this, inner = problem.gradient](std::span<const double> x,
                                                       std::span<double> gradient) {
      return with_core([&] { return inner(x, gradient); });
    };
  return shared;
}

void SharedEvaluator::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
    for (auto& [key, group] : groups_) {
      for (const Pending& p : group->pending) {
        if (!p.request->error) p.request->error = std::make_exception_ptr(StopRequested{});
        if (--p.request->remaining == 0) complete(*p.request);
      }
      pending_points_ -= group->pending.size();
      group->pending.clear();
    }
  }
  work_changed_.notify_all();
  process_freed_.notify_all();
}

SharedEvaluator::Statistics SharedEvaluator::statistics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return statistics_;
}

void SharedEvaluator::evaluate(Group& group, const PointSet& points, std::span<double> values) {
  if (current_evaluator != this) {  // not a cell's thread: nothing to share with
    evaluate_batch(group.problem, points, values);
    return;
  }
  Request request;
  request.points = points;
  request.values = values;
  submit(group, request);
}

void SharedEvaluator::evaluate_residuals(Group& group, const PointSet& points,
                                         std::span<const ResidualTarget> targets,
                                         std::span<ResidualOutcome> outcomes) {
  if (current_evaluator != this) {
    evaluate_residual_batch(group.problem, points, targets, outcomes);
    return;
  }
  Request request;
  request.points = points;
  request.targets = targets;
  request.outcomes = outcomes;
  submit(group, request);
}

void SharedEvaluator::submit(Group& group, Request& request) {
  const PointSet& points = request.points;
  if (points.size() == 0) return;
  request.remaining = points.size();
  request.owner = current_cell;
  const auto submitted = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  if (stopped_) throw StopRequested{};
  const auto now = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < points.size(); ++i)
    group.pending.push_back({&request, i, next_sequence_++, now});
  pending_points_ += points.size();
  ++waiting_cells_;
  // A cell that holds a core (hold_core()) lends it to the batches while it waits.
  if (current_holds_core) release_core();
  work_changed_.notify_all();
  request.changed.wait(lock, [&] { return request.done; });
  if (request.owner)
    request.owner->usage_.wait_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - submitted).count();
  if (current_holds_core) acquire_core(lock);
  lock.unlock();
  if (request.error) std::rethrow_exception(request.error);
}

void SharedEvaluator::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    const auto now = std::chrono::steady_clock::now();
    if (batches_ready(now) > seeking_workers_) {
      ++seeking_workers_;
      acquire_core(lock);
      --seeking_workers_;
      Batch batch;
      if (!take_batch(batch, std::chrono::steady_clock::now())) {
        release_core();  // another worker took it
        continue;
      }
      lock.unlock();
      run(batch);
      lock.lock();
      finish(batch);
      continue;
    }
    if (shutting_down_ && pending_points_ == 0) return;
    if (pending_points_ == 0) {
      work_changed_.wait(lock);
      continue;
    }
    // Points are pending but may not run yet: look again when the first runs out of patience.
    auto first_overdue = std::chrono::steady_clock::time_point::max();
    for (const auto& [key, group] : groups_)
      if (!group->pending.empty()) first_overdue = std::min(first_overdue, overdue_at(*group));
    work_changed_.wait_until(lock, first_overdue);
  }
}

std::chrono::steady_clock::time_point SharedEvaluator::overdue_at(const Group& group) const {
  return group.pending.front().since + (group.deferred ? kDeferredPatience : 1) * patience_;
}

bool SharedEvaluator::partial_may_run(const Group& group,
                                      std::chrono::steady_clock::time_point now) const {
  if (now >= overdue_at(group)) return true;
  if (waiting_cells_ != active_cells_) return false;  // more points may come
  if (!group.deferred) return true;
  // Deferred points: only if the cores would idle otherwise.
  if (running_batches_ > 0) return false;
  for (const auto& [key, other] : groups_)
    if (!other->deferred && !other->pending.empty()) return false;
  return true;
}

std::size_t SharedEvaluator::batches_ready(std::chrono::steady_clock::time_point now) const {
  if (pending_points_ == 0) return 0;
  std::size_t ready = 0;
  for (const auto& [key, group] : groups_) {
    if (group->pending.empty()) continue;
    ready += partial_may_run(*group, now) ? (group->pending.size() + lanes_ - 1) / lanes_
                                          : group->pending.size() / lanes_;
  }
  return ready;
}

bool SharedEvaluator::take_batch(Batch& batch, std::chrono::steady_clock::time_point now) {
  // Of the groups with a batch ready, the one whose oldest point came first, among those out of
  // patience first, then among full ones.
  Group* chosen = nullptr;
  int chosen_rank = 0;
  for (const auto& [key, group] : groups_) {
    if (group->pending.empty()) continue;
    const bool overdue = now >= overdue_at(*group);
    const bool full = group->pending.size() >= lanes_;
    if (!overdue && !full && !partial_may_run(*group, now)) continue;
    const int rank = overdue ? 2 : full ? 1 : 0;
    if (!chosen || rank > chosen_rank ||
        (rank == chosen_rank &&
         group->pending.front().sequence < chosen->pending.front().sequence)) {
      chosen = group.get();
      chosen_rank = rank;
    }
  }
  if (!chosen) return false;

  batch.group = chosen;
  const std::size_t count = std::min(lanes_, chosen->pending.size());
  for (std::size_t i = 0; i < count; ++i) {
    const Pending p = chosen->pending.front();
    chosen->pending.pop_front();
    const std::span<const double> x = p.request->points[p.index];
    batch.coordinates.insert(batch.coordinates.end(), x.begin(), x.end());
    batch.points.push_back(p);
    const bool residuals = !p.request->targets.empty();
    batch.targets.push_back(residuals ? p.request->targets[p.index] : ResidualTarget{});
    batch.residuals = batch.residuals || residuals;
  }
  pending_points_ -= count;
  ++running_batches_;
  batch.values.assign(count, 0.0);
  batch.outcomes.assign(count, ResidualOutcome{});
  statistics_.batches += 1;
  statistics_.partial_batches += count < lanes_ ? 1 : 0;
  statistics_.points += count;
  return true;
}

void SharedEvaluator::run(Batch& batch) {
  const double cpu_from = thread_cpu_seconds();
  struct Stamp {  // on every way out, a failure's included
    Batch& batch;
    double from;
    ~Stamp() { batch.cpu_s = thread_cpu_seconds() - from; }
  } stamp{batch, cpu_from};
  const Problem& problem = batch.group->problem;
  const std::size_t dimension = problem.dimension();
  // Points [first, first + count) of the batch.
  auto evaluate = [&](std::size_t first, std::size_t count) {
    const PointSet points{
        std::span<const double>(batch.coordinates).subspan(first * dimension, count * dimension),
        dimension};
    if (!batch.residuals) {
      evaluate_batch(problem, points, std::span<double>(batch.values).subspan(first, count));
      return;
    }
    evaluate_residual_batch(problem, points,
                            std::span<const ResidualTarget>(batch.targets).subspan(first, count),
                            std::span<ResidualOutcome>(batch.outcomes).subspan(first, count));
    for (std::size_t i = first; i < first + count; ++i)
      batch.values[i] = batch.outcomes[i].objective;
  };
  try {
    evaluate(0, batch.points.size());
    return;
  } catch (...) {
    // Some point failed: one at a time below, so that each cell gets its own point's outcome.
  }
  batch.errors.resize(batch.points.size());
  for (std::size_t i = 0; i < batch.points.size(); ++i) {
    try {
      evaluate(i, 1);
    } catch (...) {
      batch.errors[i] = std::current_exception();
    }
  }
}

void SharedEvaluator::finish(Batch& batch) {
  for (std::size_t i = 0; i < batch.points.size(); ++i) {
    const Pending& p = batch.points[i];
    Request& request = *p.request;
    if (request.owner) {
      ++request.owner->usage_.points;
      request.owner->usage_.batch_cpu_s += batch.cpu_s / static_cast<double>(batch.points.size());
    }
    if (request.targets.empty())
      request.values[p.index] = batch.values[i];
    else
      request.outcomes[p.index] = batch.outcomes[i];
    if (!batch.errors.empty() && batch.errors[i] && !request.error) request.error = batch.errors[i];
    if (--request.remaining == 0) complete(request);
  }
  --running_batches_;
  release_core();
  // A core is back, and cells may have gone on: another batch may be ready.
  work_changed_.notify_all();
}

void SharedEvaluator::complete(Request& request) {
  --waiting_cells_;
  request.done = true;
  request.changed.notify_one();
}

void SharedEvaluator::acquire_core(std::unique_lock<std::mutex>& lock) {
  if (free_cores_ > 0) {  // then nobody is queued (release_core hands a core to the queue first)
    --free_cores_;
    return;
  }
  Waiter waiter;
  core_waiters_.push_back(&waiter);
  waiter.changed.wait(lock, [&] { return waiter.granted; });
}

void SharedEvaluator::release_core() {
  if (core_waiters_.empty()) {
    ++free_cores_;
    return;
  }
  Waiter* next = core_waiters_.front();
  core_waiters_.pop_front();
  next->granted = true;
  next->changed.notify_one();
}

}  // namespace quadtune
