#include "plant/reference_table.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "plant/rk4.h"

namespace quadtune {
namespace {

using FilterState = std::array<double, kPrefilterStateSize>;

double channel(const RawReference& r, int c) {
  switch (c) {
    case 0:
      return r.x;
    case 1:
      return r.y;
    case 2:
      return r.z;
    default:
      return r.psi;
  }
}

void filter_derivative(const PrefilterSettings& filter, const RawReference& raw,
                       const FilterState& q, FilterState& dq) {
  for (int c = 0; c < kReferenceChannels; ++c)
    prefilter_derivative(filter, q.data() + c * kPrefilterOrder, channel(raw, c),
                         dq.data() + c * kPrefilterOrder);
}

std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

FilteredReference filtered_reference_of(const PrefilterSettings& filter, const double* q) {
  FilteredReference out;
  for (int c = 0; c < kReferenceChannels; ++c) {
    const double* qc = q + c * kPrefilterOrder;
    out.value[c] = prefilter_output(qc);
    out.rate[c] = prefilter_output_rate(filter, qc);
  }
  return out;
}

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

ReferenceTable::ReferenceTable(const Trajectory& trajectory, const PrefilterSettings& filter,
                               double dt)
    : steps_(step_count(trajectory.duration(), dt)), dt_(dt), duration_(trajectory.duration()) {
  require_memory(static_cast<double>(4 * steps_ + 1) * sizeof(FilteredReference) +
                     static_cast<double>(steps_ + 1) * sizeof(RawReference),
                 ("the reference table of " + std::to_string(steps_) + " steps").c_str());
  entries_.reserve(static_cast<std::size_t>(4 * steps_ + 1));
  raw_nodes_.reserve(static_cast<std::size_t>(steps_ + 1));
  FilterState q{};  // all filter states start at 0
  FilterState k1;
  auto record_node = [&](long n) {
    const RawReference raw = trajectory.at(rk4_stage_time(n, kStageStart, dt));
    filter_derivative(filter, raw, q, k1);
    entries_.push_back(filtered_reference_of(filter, q.data()));
    raw_nodes_.push_back(raw);
  };
  record_node(0);
  for (long n = 0; n < steps_; ++n) {
    rk4_advance(q, k1, dt, [&](int stage, const FilterState& y, FilterState& k) {
      entries_.push_back(filtered_reference_of(filter, y.data()));
      filter_derivative(filter, trajectory.at(rk4_stage_time(n, stage, dt)), y, k);
    });
    record_node(n + 1);
  }
}

}  // namespace quadtune
