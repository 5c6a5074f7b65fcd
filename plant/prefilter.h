#pragma once

// The reference prefilter F(s) = K pole^5 / (s + pole)^5 of docs/model.md section 3, realised as
// five cascaded first-order lags q_k' = pole (q_{k-1} - q_k), with q_0 = K r (the raw reference).
// The paper prints 10^-5 / (s+10)^5, whose DC gain is 1e-10; unity gain (K = 1) is meant
// [resolved], and K is kept as the setting `prefilter_dc_gain`.

#include <array>

namespace quadtune {

inline constexpr int kPrefilterOrder = 5;
// The four filtered channels: x_d, y_d, z_d, psi_d.
inline constexpr int kReferenceChannels = 4;
inline constexpr int kPrefilterStateSize = kPrefilterOrder * kReferenceChannels;

struct PrefilterSettings {
  double pole = 10.0;    // rad/s
  double dc_gain = 1.0;  // [resolved] unity DC gain

  bool operator==(const PrefilterSettings&) const = default;
};

// d/dt of one channel's cascade, q points to its kPrefilterOrder states.
template <class T>
void prefilter_derivative(const PrefilterSettings& f, const T* q, double raw, T* dq) {
  dq[0] = (T(f.dc_gain * raw) - q[0]) * f.pole;
  for (int k = 1; k < kPrefilterOrder; ++k) dq[k] = (q[k - 1] - q[k]) * f.pole;
}

// The filtered reference q_5 and its derivative q_5' = pole (q_4 - q_5): the x^d_2 of eq. (12).
template <class T>
T prefilter_output(const T* q) {
  return q[kPrefilterOrder - 1];
}
template <class T>
T prefilter_output_rate(const PrefilterSettings& f, const T* q) {
  return (q[kPrefilterOrder - 2] - q[kPrefilterOrder - 1]) * f.pole;
}

}  // namespace quadtune
