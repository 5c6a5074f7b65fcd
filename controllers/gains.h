#pragma once

// Gain vectors and their layouts (docs/model.md section 4).
//
//   shared (12):      [Kp_xy Ki_xy Kd_xy  Kp_z Ki_z Kd_z  Kp_phitheta Ki_phitheta Kd_phitheta
//                      Kp_psi Ki_psi Kd_psi]        x shares with y, phi with theta (the paper)
//   independent (18): one (Kp, Ki, Kd) triple per loop, in the order x y z phi theta psi

#include <array>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "quadtune/controllers/loops.h"

namespace quadtune {

template <class T>
struct PidGains {
  T kp, ki, kd;
};

template <class T>
using LoopGains = std::array<PidGains<T>, kLoopCount>;

enum class GainLayout { kShared12, kIndependent18 };

inline constexpr int gain_count(GainLayout layout) {
  return layout == GainLayout::kShared12 ? 12 : 18;
}

// The loop whose triple holds gain `index` of the shared layout's triple `triple`.
inline constexpr int kSharedTripleLoops[4][2] = {
    {kLoopX, kLoopY}, {kLoopZ, kLoopZ}, {kLoopPhi, kLoopTheta}, {kLoopPsi, kLoopPsi}};

// Expands a gain vector of either layout into one triple per loop. The caller checks the size.
template <class T>
LoopGains<T> expand_gains(GainLayout layout, std::span<const T> k) {
  LoopGains<T> gains;
  if (layout == GainLayout::kIndependent18) {
    for (int loop = 0; loop < kLoopCount; ++loop)
      gains[loop] = {k[3 * loop], k[3 * loop + 1], k[3 * loop + 2]};
    return gains;
  }
  for (int triple = 0; triple < 4; ++triple)
    for (int loop : kSharedTripleLoops[triple])
      gains[loop] = {k[3 * triple], k[3 * triple + 1], k[3 * triple + 2]};
  return gains;
}

// The paper's gains, section IV (docs/model.md section 8), in the shared layout.
inline constexpr std::array<double, 12> kPaperGains = {22.14, 1.27, 10.82, 24.53, 1.01, 12.49,
                                                       7.0,   0.2,  2.16,  5.06,  6.07, 0.8};

// The paper's gains in the given layout.
std::vector<double> paper_gains(GainLayout layout);

// The names of the gains of a layout, such as "Kp_xy" or "Kd_theta".
std::vector<std::string> gain_names(GainLayout layout);

// Search box for one gain (docs/model.md section 7) [resolved]: Kp in [0, 40], Ki in [0, 10],
// Kd in [0, 20].
struct GainBox {
  double kp_max = 40.0;
  double ki_max = 10.0;
  double kd_max = 20.0;

  bool operator==(const GainBox&) const = default;
};

std::vector<double> gain_upper_bounds(GainLayout layout, const GainBox& box = {});

// Parses "paper" or comma-separated numbers into a gain vector of `layout`. Throws
// std::invalid_argument with a one-line message for a wrong count, a non-number, NaN or infinity.
std::vector<double> parse_gains(std::string_view text, GainLayout layout);
// Comma-separated finite numbers, as many as there are; "gain N is not a number: '...'" otherwise.
std::vector<double> parse_gain_list(std::string_view text);

}  // namespace quadtune
