#pragma once

// The non-dominated set of every point a multi-objective run has evaluated (bbob-biobj's
// archive): a point enters unless an archived one dominates or equals it, and then evicts those
// it dominates. So the archive is the run's Pareto front approximation whatever the algorithm
// keeps in its population, and its hypervolume never decreases.

#include <cstddef>
#include <span>
#include <vector>

#include "quadtune/optimizers/pareto.h"

namespace quadtune {

// One archived point: its coordinates, its objective vector and the evaluation that found it
// (1 for the first).
struct ParetoPoint {
  std::vector<double> x, f;
  std::size_t evaluation = 0;
};

class ParetoArchive {
 public:
  explicit ParetoArchive(std::size_t objectives) : objectives_(objectives) {}

  // Adds (x, f) unless an archived point dominates or equals f; returns whether it was added.
  bool insert(std::span<const double> x, std::span<const double> f, std::size_t evaluation);

  // With 2 objectives, sorted by the first (so the second decreases); otherwise in the order of
  // insertion.
  const std::vector<ParetoPoint>& points() const { return points_; }
  std::size_t size() const { return points_.size(); }
  std::size_t objectives() const { return objectives_; }
  // Every archived objective vector, one after another.
  std::vector<double> values() const;

  // The normalised hypervolume of the archive in `reference`'s frame (2 objectives).
  double hypervolume(const HypervolumeReference& reference) const;

 private:
  std::size_t objectives_;
  std::vector<ParetoPoint> points_;
};

}  // namespace quadtune
