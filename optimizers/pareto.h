#pragma once

// Pareto dominance and the indicators of multi-objective optimization, for minimisation in every
// objective:
//
//   - dominance and non-dominated filtering (any number of objectives);
//   - the fast non-dominated sort and crowding distance of NSGA-II (Deb, Pratap, Agarwal &
//     Meyarivan, IEEE TEVC 6(2), 2002, sections III-A and III-B);
//   - the exact hypervolume of a 2-D set against a reference point (a sweep over the points
//     sorted by the first objective, O(n log n));
//   - the normalisation of bbob-biobj (Brockhoff, Tusar, Auger & Hansen, "Using well-understood
//     single-objective functions in multiobjective black-box optimization test suites", 2016,
//     and COCO's logger_biobj.c): f' = (f - ideal) / (nadir - ideal), the reference point the
//     nadir, (1, 1) once normalised, so a hypervolume lies in [0, 1];
//   - three representative points of a 2-D front: each objective's best and the knee.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace quadtune {

// Whether a dominates b: no worse in every objective and better in at least one.
bool dominates(std::span<const double> a, std::span<const double> b);

// The indices, in increasing order, of the points of `values` (count points of `objectives`
// values each, one after another) that no other point dominates. Of several equal points only the
// first is kept, so the result has no two equal vectors. A point with a NaN is never kept.
std::vector<std::size_t> non_dominated_indices(std::span<const double> values,
                                               std::size_t objectives);

// Deb's fast non-dominated sort: the fronts, best first, each a list of indices in increasing
// order (NSGA-II's F_1, F_2, ...). Equal points share a front.
std::vector<std::vector<std::size_t>> non_dominated_fronts(std::span<const double> values,
                                                           std::size_t objectives);

// NSGA-II's crowding distance of each member of one front (indices into `values`): per objective,
// the front sorted by it (ties by index), the two ends infinite and every other member adding
// the gap between its neighbours divided by the objective's range (nothing where the range is 0).
std::vector<double> crowding_distances(std::span<const double> values, std::size_t objectives,
                                       std::span<const std::size_t> front);

// The exact hypervolume dominated by 2-D points (x0, y0, x1, y1, ...) and bounded by `reference`:
// the area of the union of the boxes [f0, r0] x [f1, r1] over the points with f0 < r0 and
// f1 < r1. Points outside the reference box add nothing; dominated or repeated ones are harmless.
double hypervolume_2d(std::span<const double> points, std::span<const double> reference);

// The fixed frame a problem's hypervolume is measured in (bbob-biobj's): objectives normalised by
// the ideal and nadir points, and the reference point the nadir, (1, 1) once normalised.
struct HypervolumeReference {
  std::vector<double> ideal, nadir;  // nadir[i] > ideal[i]
  // Where the numbers come from, for the record: e.g. "configs/mo_reference.json version 1".
  std::string source;
  // The hypervolume of the problem's reference front in this frame, where one is known: the
  // hypervolume gap of a run is this minus its own.
  std::optional<double> front_hypervolume;

  // An empty string when usable, or a one-line reason why not.
  std::string validate() const;
  // (f - ideal) / (nadir - ideal), objective by objective.
  std::vector<double> normalise(std::span<const double> f) const;
  // The normalised hypervolume of objective vectors (count x 2, one after another) against (1, 1).
  double hypervolume(std::span<const double> values) const;
};

// The best point in each objective and the knee of a 2-D non-dominated set, as indices into it.
//
// The knee is the point farthest from the line through the two extremes (the best in objective 0
// and the best in objective 1), measured in the normalised objectives, on the side of the ideal
// point: where that distance is largest the front bulges most towards the ideal, so moving away
// in either direction gives up the most in one objective per unit gained in the other (Das 1999;
// Branke, Deb, Dierolf & Osswald, PPSN 2004). Ties go to the point with the smaller normalised
// sum, then to the smaller index. With fewer than three points, or where no point lies on the
// ideal's side of the line (a front that is straight or concave), the knee is the point with the
// smallest normalised sum of objectives.
struct FrontPoints {
  std::size_t best_first = 0;   // lowest objective 0 (ties: lowest objective 1)
  std::size_t best_second = 0;  // lowest objective 1 (ties: lowest objective 0)
  std::size_t knee = 0;
};
// `values`: count x 2 objective vectors (a non-empty set, normally non-dominated), normalised by
// `reference` (or taken as they are without one).
FrontPoints front_points(std::span<const double> values,
                         const std::optional<HypervolumeReference>& reference);

}  // namespace quadtune
