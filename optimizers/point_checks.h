#pragma once

// Checks of points that come from outside the optimizers (the Python package's problems,
// python/src/conversions.h, and a python: optimizer's requests, optimizers/python_optimizer.h),
// before they are evaluated, with one message for both.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace quadtune {

// An empty string when every coordinate of `points` (`dimension` each) is finite and, unless
// `lower` is empty, inside [lower, upper]; otherwise a one-line reason naming the first that is
// not, as `what[j]` for one point or `what[i, j]` for rows: "X[2, 1] is nan: every coordinate
// must be finite", "x[1] = 99 is outside the box [-5.12, 5.12]".
std::string points_error(std::span<const double> points, std::size_t dimension,
                         std::span<const double> lower, std::span<const double> upper,
                         std::string_view what, bool one_point);

}  // namespace quadtune
