#pragma once

// For optimizers whose own arithmetic runs outside the calling thread: a `python:` optimizer's
// Python process (optimizers/python_optimizer.h). Whoever runs the thread's cell installs a host
// here (a campaign: campaign/campaign.cpp, and its shared lanes, campaign/shared_evaluator.h),
// to learn when the thread waits for that work, so that the lanes do not wait for the thread's
// points meanwhile; to bound how many such processes are alive at once (each holds its
// interpreter's memory); and to tell the waiting optimizer when its cell is abandoned (a stopped
// campaign), which it would otherwise learn only at its next evaluation. Without a host
// (`quadtune tune`) the waits and slots are no-ops and nothing stops a run.

namespace quadtune {

class ExternalWorkHost {
 public:
  // The thread waits for work outside it and submits no point until leave_external_work().
  virtual void enter_external_work() = 0;
  virtual void leave_external_work() = 0;
  // Waits until one more external process may start; between enter and leave only.
  virtual void acquire_external_process() = 0;
  virtual void release_external_process() = 0;
  // Whether the cell is abandoned: the waiting optimizer then stops, throwing StopRequested.
  // From the host's thread, while it waits, so it must be cheap.
  virtual bool stop_requested() const = 0;

 protected:
  ~ExternalWorkHost() = default;
};

// The calling thread's host, or null.
ExternalWorkHost* external_work_host();

// Installs `host` as the calling thread's for its lifetime (the one before is restored).
class ScopedExternalWorkHost {
 public:
  explicit ScopedExternalWorkHost(ExternalWorkHost* host);
  ~ScopedExternalWorkHost();
  ScopedExternalWorkHost(const ScopedExternalWorkHost&) = delete;
  ScopedExternalWorkHost& operator=(const ScopedExternalWorkHost&) = delete;

 private:
  ExternalWorkHost* previous_;
};

// Calls the calling thread's host's `begin` on construction and `end` on destruction, if there
// is a host.
template <void (ExternalWorkHost::*begin)(), void (ExternalWorkHost::*end)()>
class ExternalWorkScope {
 public:
  ExternalWorkScope() : host_(external_work_host()) {
    if (host_) (host_->*begin)();
  }
  ~ExternalWorkScope() {
    if (host_) (host_->*end)();
  }
  ExternalWorkScope(const ExternalWorkScope&) = delete;
  ExternalWorkScope& operator=(const ExternalWorkScope&) = delete;

 private:
  ExternalWorkHost* host_;
};

// The calling thread waits for external work for this object's lifetime.
using ExternalWait = ExternalWorkScope<&ExternalWorkHost::enter_external_work,
                                       &ExternalWorkHost::leave_external_work>;
// One external process may run for this object's lifetime; construct it inside an ExternalWait.
using ExternalProcessSlot = ExternalWorkScope<&ExternalWorkHost::acquire_external_process,
                                              &ExternalWorkHost::release_external_process>;

}  // namespace quadtune
