#include "quadtune/plant/reference_table.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace quadtune {
namespace {

std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

long step_count(double duration, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw std::invalid_argument("dt must be a positive finite number of seconds");
  const double exact = duration / dt;
  const double rounded = std::round(exact);
  // Beyond 1e15 steps no table fits in any memory (and a long could not hold every count).
  if (!(rounded <= 1e15))
    throw std::invalid_argument("dt = " + short_number(dt) + " s would need " +
                                short_number(exact) + " steps for T = " + short_number(duration) +
                                " s, far more than fits in memory: choose a larger dt");
  if (rounded < 1.0 || std::abs(exact - rounded) > 1e-9 * std::max(1.0, rounded))
    throw std::invalid_argument("dt = " + std::to_string(dt) + " s does not divide T = " +
                                std::to_string(duration) + " s into whole steps");
  return static_cast<long>(rounded);
}

void require_memory(double bytes, const char* what) {
  const double memory =
      static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  if (bytes > memory)
    throw std::invalid_argument(std::string(what) + " would need " +
                                short_number(bytes / 1073741824.0) + " GiB, more than the " +
                                short_number(memory / 1073741824.0) +
                                " GiB of this machine's memory: choose a larger dt");
}

void require_table_memory(long steps) {
  require_memory(static_cast<double>(4 * steps + 1) * sizeof(FilteredReference) +
                     static_cast<double>(steps + 1) * sizeof(RawReference),
                 ("the reference table of " + std::to_string(steps) + " steps").c_str());
}

ReferenceTable::ReferenceTable(const Trajectory& trajectory, const PrefilterSettings& filter,
                               double dt)
    : steps_(step_count(trajectory.duration(), dt)), dt_(dt), duration_(trajectory.duration()) {
  require_table_memory(steps_);
  PrefilterIntegration filter_run(trajectory, filter, dt);
  entries_.resize(static_cast<std::size_t>(4 * steps_ + 1));
  raw_nodes_.resize(static_cast<std::size_t>(steps_ + 1));
  filter_run.node(0, entries_[0], raw_nodes_[0]);
  for (long n = 0; n < steps_; ++n) {
    FilteredReference* step = &entries_[static_cast<std::size_t>(4 * n)];
    filter_run.step(n, step + 1);
    filter_run.node(n + 1, step[4], raw_nodes_[static_cast<std::size_t>(n + 1)]);
  }
}

}  // namespace quadtune
