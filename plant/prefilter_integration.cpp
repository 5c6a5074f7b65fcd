#include "quadtune/plant/prefilter_integration.h"

#include "quadtune/plant/rk4.h"

namespace quadtune {
namespace {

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

template <class State>
void filter_derivative(const PrefilterSettings& filter, const RawReference& raw, const State& q,
                       State& dq) {
  for (int c = 0; c < kReferenceChannels; ++c)
    prefilter_derivative(filter, q.data() + c * kPrefilterOrder, channel(raw, c),
                         dq.data() + c * kPrefilterOrder);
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

PrefilterIntegration::PrefilterIntegration(const Trajectory& trajectory,
                                           const PrefilterSettings& filter, double dt)
    : trajectory_(trajectory), filter_(filter), dt_(dt) {}

void PrefilterIntegration::node(long n, FilteredReference& node, RawReference& raw) {
  raw = trajectory_.at(rk4_stage_time(n, kStageStart, dt_));
  filter_derivative(filter_, raw, q_, k1_);
  node = filtered_reference_of(filter_, q_.data());
}

void PrefilterIntegration::step(long n, FilteredReference* stages) {
  rk4_advance(q_, k1_, dt_, [&](int stage, const FilterState& y, FilterState& k) {
    stages[stage - 1] = filtered_reference_of(filter_, y.data());
    filter_derivative(filter_, trajectory_.at(rk4_stage_time(n, stage, dt_)), y, k);
  });
}

}  // namespace quadtune
