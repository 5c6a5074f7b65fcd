#pragma once

// A problem's batch objective over many rows on several threads, for Problem.evaluate(X,
// threads=N): the rows split into N consecutive parts of whole SIMD lanes (the last may be
// shorter), one std::thread each. A point's value does not depend on its lane or its companions
// (problems/quadrotor_batch.h), so every row's value is the one thread's.

#include <cstddef>
#include <span>

#include "quadtune/optimizers/problem.h"

namespace quadtune::python {

// values[i] = f(points[i]); rethrows the first part's exception once every thread has ended.
void evaluate_rows(const Problem& problem, const PointSet& points, std::span<double> values,
                   std::size_t threads);

}  // namespace quadtune::python
