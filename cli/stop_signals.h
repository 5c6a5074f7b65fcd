#pragma once

// SIGINT and SIGTERM as a request to stop (`quadtune campaign`, docs/guarantees.md). While a
// StopSignals lives, the first of them is caught and its number stored; the handler also restores
// the default action, so that a second signal ends the process at once (which a campaign survives
// too: a record is complete or absent).

#include <atomic>
#include <string>

namespace quadtune::cli {

class StopSignals {
 public:
  StopSignals();   // installs the handlers
  ~StopSignals();  // restores the previous ones
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The number of the signal caught, or 0. Set from the handler.
  const std::atomic<int>& caught() const;
};

// "SIGINT", "SIGTERM", or "signal N".
std::string signal_name(int signal);

}  // namespace quadtune::cli
