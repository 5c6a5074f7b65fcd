#include "quadtune/optimizers/pareto.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace quadtune {
namespace {

std::span<const double> point_of(std::span<const double> values, std::size_t objectives,
                                 std::size_t i) {
  return values.subspan(i * objectives, objectives);
}

bool has_nan(std::span<const double> f) {
  return std::any_of(f.begin(), f.end(), [](double v) { return std::isnan(v); });
}

}  // namespace

bool dominates(std::span<const double> a, std::span<const double> b) {
  bool better = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!(a[k] <= b[k])) return false;
    better = better || a[k] < b[k];
  }
  return better;
}

std::vector<std::size_t> non_dominated_indices(std::span<const double> values,
                                               std::size_t objectives) {
  const std::size_t count = objectives == 0 ? 0 : values.size() / objectives;
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < count; ++i) {
    const std::span<const double> fi = point_of(values, objectives, i);
    if (has_nan(fi)) continue;
    bool keep = true;
    for (std::size_t j = 0; j < count && keep; ++j) {
      if (j == i) continue;
      const std::span<const double> fj = point_of(values, objectives, j);
      if (has_nan(fj)) continue;
      // Dominated, or equal to an earlier point.
      keep = !dominates(fj, fi) && !(j < i && std::equal(fi.begin(), fi.end(), fj.begin()));
    }
    if (keep) kept.push_back(i);
  }
  return kept;
}

std::vector<std::vector<std::size_t>> non_dominated_fronts(std::span<const double> values,
                                                           std::size_t objectives) {
  const std::size_t count = objectives == 0 ? 0 : values.size() / objectives;
  std::vector<std::vector<std::size_t>> dominated_by(count);  // S_p: the points p dominates
  std::vector<std::size_t> domination_count(count, 0);        // n_p: the points dominating p
  std::vector<std::vector<std::size_t>> fronts(1);
  for (std::size_t p = 0; p < count; ++p) {
    for (std::size_t q = 0; q < count; ++q) {
      if (dominates(point_of(values, objectives, p), point_of(values, objectives, q)))
        dominated_by[p].push_back(q);
      else if (dominates(point_of(values, objectives, q), point_of(values, objectives, p)))
        ++domination_count[p];
    }
    if (domination_count[p] == 0) fronts[0].push_back(p);
  }
  while (!fronts.back().empty()) {
    std::vector<std::size_t> next;
    for (std::size_t p : fronts.back())
      for (std::size_t q : dominated_by[p])
        if (--domination_count[q] == 0) next.push_back(q);
    std::sort(next.begin(), next.end());
    fronts.push_back(std::move(next));
  }
  fronts.pop_back();
  return fronts;
}

std::vector<double> crowding_distances(std::span<const double> values, std::size_t objectives,
                                       std::span<const std::size_t> front) {
  const std::size_t n = front.size();
  std::vector<double> distance(n, 0.0);
  if (n <= 2) {
    std::fill(distance.begin(), distance.end(), std::numeric_limits<double>::infinity());
    return distance;
  }
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < objectives; ++k) {
    auto f = [&](std::size_t i) { return values[front[i] * objectives + k]; };
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return f(a) < f(b); });
    distance[order.front()] = std::numeric_limits<double>::infinity();
    distance[order.back()] = std::numeric_limits<double>::infinity();
    const double range = f(order.back()) - f(order.front());
    if (!(range > 0.0) || !std::isfinite(range)) continue;
    for (std::size_t r = 1; r + 1 < n; ++r)
      distance[order[r]] += (f(order[r + 1]) - f(order[r - 1])) / range;
  }
  return distance;
}

double hypervolume_2d(std::span<const double> points, std::span<const double> reference) {
  if (reference.size() != 2) throw std::invalid_argument("hypervolume_2d needs a 2-D reference");
  std::vector<std::pair<double, double>> inside;
  for (std::size_t i = 0; i + 1 < points.size(); i += 2)
    if (points[i] < reference[0] && points[i + 1] < reference[1])
      inside.emplace_back(points[i], points[i + 1]);
  std::sort(inside.begin(), inside.end());
  // Sweep by increasing f0: each point that lowers the best f1 so far adds the strip between
  // that f1 and its own, from its f0 to the reference.
  double volume = 0.0;
  double lowest = reference[1];
  for (const auto& [f0, f1] : inside) {
    if (f1 >= lowest) continue;
    volume += (reference[0] - f0) * (lowest - f1);
    lowest = f1;
  }
  return volume;
}

std::string HypervolumeReference::validate() const {
  if (ideal.size() != 2 || nadir.size() != 2)
    return "a hypervolume reference needs an ideal and a nadir point of 2 objectives";
  for (std::size_t k = 0; k < 2; ++k)
    if (!std::isfinite(ideal[k]) || !std::isfinite(nadir[k]) || !(nadir[k] > ideal[k]))
      return "a hypervolume reference needs finite points with nadir > ideal in every objective";
  if (front_hypervolume && !(*front_hypervolume >= 0.0 && *front_hypervolume <= 1.0))
    return "a reference front's normalised hypervolume must lie in [0, 1]";
  return "";
}

std::vector<double> HypervolumeReference::normalise(std::span<const double> f) const {
  std::vector<double> out(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) out[k] = (f[k] - ideal[k]) / (nadir[k] - ideal[k]);
  return out;
}

double HypervolumeReference::hypervolume(std::span<const double> values) const {
  std::vector<double> normalised;
  normalised.reserve(values.size());
  for (std::size_t i = 0; i + 1 < values.size(); i += 2)
    for (double v : normalise(values.subspan(i, 2))) normalised.push_back(v);
  const double unit[2] = {1.0, 1.0};
  return hypervolume_2d(normalised, unit);
}

FrontPoints front_points(std::span<const double> values,
                         const std::optional<HypervolumeReference>& reference) {
  const std::size_t count = values.size() / 2;
  if (count == 0) throw std::invalid_argument("front_points needs at least one point");
  std::vector<double> p(values.begin(), values.end());
  if (reference)
    for (std::size_t i = 0; i < count; ++i) {
      const std::vector<double> n = reference->normalise(values.subspan(2 * i, 2));
      p[2 * i] = n[0];
      p[2 * i + 1] = n[1];
    }
  auto lexicographic = [&](std::size_t first, std::size_t second) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < count; ++i) {
      const double a = p[2 * i + first], b = p[2 * best + first];
      if (a < b || (a == b && p[2 * i + second] < p[2 * best + second])) best = i;
    }
    return best;
  };
  FrontPoints out;
  out.best_first = lexicographic(0, 1);
  out.best_second = lexicographic(1, 0);
  auto sum = [&](std::size_t i) { return p[2 * i] + p[2 * i + 1]; };
  std::size_t smallest_sum = 0;
  for (std::size_t i = 1; i < count; ++i)
    if (sum(i) < sum(smallest_sum)) smallest_sum = i;
  out.knee = smallest_sum;
  const double a0 = p[2 * out.best_first], a1 = p[2 * out.best_first + 1];
  const double d0 = p[2 * out.best_second] - a0, d1 = p[2 * out.best_second + 1] - a1;
  const double length = std::hypot(d0, d1);
  if (count < 3 || !(length > 0.0)) return out;
  // The distance to the line from the best-first point to the best-second one, positive on the
  // ideal's side: minus the cross product of the line's direction and the point's offset.
  double farthest = 0.0;
  bool found = false;
  for (std::size_t i = 0; i < count; ++i) {
    const double distance = -(d0 * (p[2 * i + 1] - a1) - d1 * (p[2 * i] - a0)) / length;
    if (!(distance > 0.0)) continue;
    if (!found || distance > farthest || (distance == farthest && sum(i) < sum(out.knee))) {
      farthest = distance;
      out.knee = i;
      found = true;
    }
  }
  if (!found) out.knee = smallest_sum;
  return out;
}

}  // namespace quadtune
