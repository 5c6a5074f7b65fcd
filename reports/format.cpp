#include "quadtune/reports/format.h"

#include <cctype>

#include <cmath>
#include <cstdio>

#include "quadtune/reports/campaign_data.h"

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

std::string format_point(const std::vector<double>& x) {
  std::string out = "[";
  for (std::size_t i = 0; i < x.size(); ++i) out += (i ? ", " : "") + format_number(x[i], 10);
  return out + "]";
}

std::string format_tolerance(double tau) {
  const long k = std::lround(-std::log10(tau));
  if (k > 0 && std::pow(10.0, static_cast<double>(-k)) == tau) return "1e-" + std::to_string(k);
  return format_number(tau);
}

std::string format_percent(double fraction) {
  return format_number(100.0 * fraction, 3) + "%";
}

std::string slug(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return out;
}

}  // namespace quadtune::reports
