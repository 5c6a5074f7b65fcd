#include "reports/format.h"

#include <cmath>
#include <cstdio>

#include "reports/campaign_data.h"

namespace quadtune::reports {

std::string format_number(double value, int digits) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (std::isnan(value)) return "nan";
  char text[64];
  std::snprintf(text, sizeof(text), "%.*g", digits, value);
  return text;
}

std::string format_j(double j) {
  if (!std::isfinite(j) || j > kDivergencePenalty + 1.0) return "no finite J";
  if (j >= kDivergencePenalty) return format_number(j, 7) + " (diverged)";
  return format_number(j, 4);
}

std::string format_seconds(double seconds) {
  if (!std::isfinite(seconds)) return format_number(seconds);
  const double magnitude = std::fabs(seconds);
  if (magnitude >= 1.0 || magnitude == 0.0) return format_number(seconds, 3) + " s";
  if (magnitude >= 1e-3) return format_number(seconds * 1e3, 3) + " ms";
  if (magnitude >= 1e-6) return format_number(seconds * 1e6, 3) + " us";
  return format_number(seconds * 1e9, 3) + " ns";
}

std::string format_ratio(double ratio) {
  return format_number(ratio, 2) + "x";
}

std::string format_p(double p) {
  if (p < 1e-4) return "< 1e-4";
  return format_number(p, 3);
}

std::string target_name(int k) {
  return "f*(1+10^-" + std::to_string(k) + ")";
}

std::string format_percent(double fraction) {
  return format_number(100.0 * fraction, 3) + "%";
}

}  // namespace quadtune::reports
