#pragma once

// Values that may differ from lane to lane. A flight's parameters and tables have a lane type P:
// a double when every lane flies the same settings (one flight, or candidates side by side), or
// the SIMD batch itself when each lane flies settings of its own (variants side by side,
// problems/variant_batch.h). Lane i of a per-lane value is computed from lane i's own settings
// with the same double arithmetic as a single flight's, so that the lanes hold the bits a single
// flight holds.

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <span>
#include <type_traits>
#include <utility>

namespace quadtune {

// Lanes of P: 1 for a double, P::size for a batch.
template <class P>
constexpr std::size_t lane_count() {
  if constexpr (std::is_floating_point_v<P>)
    return 1;
  else
    return P::size;
}

// The batch whose lane i is value_of(i), put together in registers. Lanes stored one by one and
// loaded back as one vector would stall the load: it cannot be forwarded from eight narrower
// stores, and waits until they reach the cache (44% of a variant batch's control instants went
// to that wait).
template <class Batch, class ValueOf>
Batch batch_of_lanes(ValueOf&& value_of) {
  return [&]<std::size_t... Lane>(std::index_sequence<Lane...>) {
    return Batch{static_cast<double>(value_of(Lane))...};
  }
  (std::make_index_sequence<Batch::size>());
}

// field(sources[i]) in lane i; lanes past the sources repeat the last one. For a double, the
// first source's value.
template <class P, class Source, class Field>
P per_lane(std::span<const Source> sources, Field&& field) {
  if constexpr (std::is_floating_point_v<P>) {
    return std::invoke(field, sources[0]);
  } else {
    return batch_of_lanes<P>([&](std::size_t lane) {
      return std::invoke(field, sources[std::min(lane, sources.size() - 1)]);
    });
  }
}

// One table per lane, read at the same index in every lane (at), or each lane at its own
// (at_lanes).
template <class P>
struct LaneTables {
  std::array<const double*, lane_count<P>()> tables{};

  bool present() const { return tables[0] != nullptr; }
  P at(long index) const {
    if constexpr (std::is_floating_point_v<P>) {
      return tables[0][index];
    } else {
      return batch_of_lanes<P>([&](std::size_t lane) { return tables[lane][index]; });
    }
  }
  // Lane i of the batch T from table i (the only one for a double P) at index[i]: the lanes of a
  // refilled batch, each at its own step.
  template <class T, std::size_t kLanes>
  T at_lanes(const std::array<long, kLanes>& index) const {
    static_assert(kLanes == T::size);
    return batch_of_lanes<T>(
        [&](std::size_t lane) { return tables[std::min(lane, tables.size() - 1)][index[lane]]; });
  }
};

}  // namespace quadtune
