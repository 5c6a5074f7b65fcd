#include "quadtune/optimizers/point_checks.h"

#include <charconv>
#include <cmath>

namespace quadtune {
namespace {

std::string number_text(double v) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof(text), v).ptr);
}

}  // namespace

std::string points_error(std::span<const double> points, std::size_t dimension,
                         std::span<const double> lower, std::span<const double> upper,
                         std::string_view what, bool one_point) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double v = points[i];
    const std::size_t j = i % dimension;
    const bool finite = std::isfinite(v);
    if (finite && (lower.empty() || (v >= lower[j] && v <= upper[j]))) continue;
    const std::string where = std::string(what) + "[" +
                              (one_point ? "" : std::to_string(i / dimension) + ", ") +
                              std::to_string(j) + "]";
    if (!finite) return where + " is " + number_text(v) + ": every coordinate must be finite";
    return where + " = " + number_text(v) + " is outside the box [" + number_text(lower[j]) + ", " +
           number_text(upper[j]) + "]";
  }
  return "";
}

}  // namespace quadtune
