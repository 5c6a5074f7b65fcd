// The quadrotor's exact residual Jacobian (problems/quadrotor_derivatives.h, forward-mode Jets)
// against central differences of QuadrotorTuningProblem::residuals.
//
// The residuals are only piecewise smooth: where the tilt limit binds, or a rotor's squared speed
// is clamped at 0, a difference step that crosses a switch measures a secant. At the points
// below, steps of 1e-4 and 1e-5 relative disagree with the Jets by up to 5.1e-3 and 3.5e-3
// (Frobenius norm of the difference over that of the Jacobian), 1e-6 agrees to 2.2e-8, and
// 1e-7 and 1e-8 lose digits to rounding (up to 2.3e-7 and 2.0e-6). So the step is
// 1e-6 max(1, |x_j|) and the tolerance 1e-5, on the whole matrix: column by column, the weakest
// columns (the yaw gains') lose more to rounding, up to 1.1e-4 at that step.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "quadtune/optimizers/random.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/problems/quadrotor_derivatives.h"

namespace quadtune {
namespace {

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double e) { return std::isfinite(e); });
}

// ||J_jets - J_differences||_F / ||J_jets||_F at x.
double relative_error(const QuadrotorTuningProblem& p, const std::vector<double>& x,
                      const std::vector<double>& jacobian) {
  const std::size_t n = p.dimension(), m = p.residual_count();
  std::vector<double> up(m), down(m);
  double error = 0.0, norm = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double> xp = x, xm = x;
    const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
    xp[j] += h;
    xm[j] -= h;
    double f = 0;
    EXPECT_TRUE(p.residuals(xp, up, f));
    EXPECT_TRUE(p.residuals(xm, down, f));
    for (std::size_t i = 0; i < m; ++i) {
      const double difference = (up[i] - down[i]) / (xp[j] - xm[j]);
      error += (difference - jacobian[i * n + j]) * (difference - jacobian[i * n + j]);
      norm += jacobian[i * n + j] * jacobian[i * n + j];
    }
  }
  return std::sqrt(error / norm);
}

// Five points uniform in the middle 80% of the step box (seed 7: the first five of seven draws
// whose Jacobian is finite; the other two are NaN, see the known issue below), and the paper's
// gains. Measured errors: 2.1e-8, 2.0e-8, 9.6e-9, 1.4e-8, 2.2e-8, and 3.6e-9 at the paper's.
TEST(QuadrotorDerivatives, ResidualJacobianMatchesCentralDifferences) {
  const QuadrotorTuningProblem p = make_quadrotor_problem("step");
  const std::size_t n = p.dimension(), m = p.residual_count();
  Random random(7);
  std::vector<std::vector<double>> points;
  int draws = 0;
  while (points.size() < 5 && draws < 50) {
    ++draws;
    std::vector<double> x(n);
    for (std::size_t j = 0; j < n; ++j) {
      const double w = p.upper_bounds()[j] - p.lower_bounds()[j];
      x[j] = random.uniform(p.lower_bounds()[j] + 0.1 * w, p.upper_bounds()[j] - 0.1 * w);
    }
    std::vector<double> r(m), jacobian(m * n);
    double f = 0;
    if (quadrotor_residual_jacobian(p, x, r, jacobian, f) && all_finite(jacobian))
      points.push_back(x);
  }
  ASSERT_EQ(points.size(), 5u);
  points.push_back(p.paper_point());
  for (const std::vector<double>& x : points) {
    std::vector<double> r(m), jacobian(m * n), plain(m);
    double f = 0, plain_f = 0;
    ASSERT_TRUE(quadrotor_residual_jacobian(p, x, r, jacobian, f));
    ASSERT_TRUE(p.residuals(x, plain, plain_f));
    EXPECT_NEAR(f, plain_f, 1e-12 * plain_f);
    for (std::size_t i = 0; i < m; ++i) ASSERT_NEAR(r[i], plain[i], 1e-14) << i;
    EXPECT_LT(relative_error(p, x, jacobian), 1e-5);
  }
}

// Where a rotor's commanded squared speed is negative, sqrt(max(w2, 0)) = sqrt(0) on Jets had the
// derivative 0 * inf = NaN, which spread through every later sample; rotor_speed (plant/rotor.h)
// now floors at the smallest normal double, so the derivative is the true 0. One point in three
// of the middle of the step box hits it, e.g. the one below (J = 11.46, no divergence).
TEST(QuadrotorDerivatives, ResidualJacobianIsFiniteWhereARotorStops) {
  const QuadrotorTuningProblem p = make_quadrotor_problem("step");
  const std::vector<double> x = {28.140, 8.594, 3.879, 32.541, 2.130, 2.881,
                                 30.641, 8.206, 6.115, 26.973, 7.046, 11.539};
  std::vector<double> r(p.residual_count()), jacobian(p.residual_count() * p.dimension());
  std::vector<double> gradient(p.dimension());
  double f = 0;
  ASSERT_TRUE(quadrotor_residual_jacobian(p, x, r, jacobian, f));
  EXPECT_TRUE(all_finite(jacobian));
  quadrotor_gradient(p, x, gradient);
  EXPECT_TRUE(all_finite(gradient));
}

}  // namespace
}  // namespace quadtune
