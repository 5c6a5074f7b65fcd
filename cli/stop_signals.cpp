#include "quadtune/cli/stop_signals.h"

#include <signal.h>

namespace quadtune::cli {
namespace {

std::atomic<int> caught_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "stored from a signal handler");

struct sigaction previous_int, previous_term;

void on_stop_signal(int signal) {
  caught_signal.store(signal);
}

}  // namespace

StopSignals::StopSignals() {
  caught_signal.store(0);
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: a second signal takes the default action. SA_RESTART: system calls go on.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

const std::atomic<int>& StopSignals::caught() const {
  return caught_signal;
}

std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace quadtune::cli
