#include "quadtune/optimizers/pareto_archive.h"

#include <algorithm>

namespace quadtune {

bool ParetoArchive::insert(std::span<const double> x, std::span<const double> f,
                           std::size_t evaluation) {
  for (const ParetoPoint& p : points_)
    if (dominates(p.f, f) || std::equal(f.begin(), f.end(), p.f.begin())) return false;
  std::erase_if(points_, [&](const ParetoPoint& p) { return dominates(f, p.f); });
  ParetoPoint point{{x.begin(), x.end()}, {f.begin(), f.end()}, evaluation};
  auto at = points_.end();
  if (objectives_ == 2)
    at = std::lower_bound(points_.begin(), points_.end(), f[0],
                          [](const ParetoPoint& p, double f0) { return p.f[0] < f0; });
  points_.insert(at, std::move(point));
  return true;
}

std::vector<double> ParetoArchive::values() const {
  std::vector<double> out;
  out.reserve(points_.size() * objectives_);
  for (const ParetoPoint& p : points_) out.insert(out.end(), p.f.begin(), p.f.end());
  return out;
}

double ParetoArchive::hypervolume(const HypervolumeReference& reference) const {
  // Sorted by f0 with f1 decreasing: the sweep of hypervolume_2d without its sort.
  double volume = 0.0;
  double lowest = 1.0;
  for (const ParetoPoint& p : points_) {
    const std::vector<double> n = reference.normalise(p.f);
    if (!(n[0] < 1.0 && n[1] < lowest)) continue;
    volume += (1.0 - n[0]) * (lowest - n[1]);
    lowest = n[1];
  }
  return volume;
}

}  // namespace quadtune
