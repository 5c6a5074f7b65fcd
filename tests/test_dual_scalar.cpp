// The simulation is templated on its scalar (plant/scalar.h): a forward-mode dual number runs the
// same closed loop and yields dJ/dk. Its value must be the double path's J, and its derivative a
// finite difference of it (docs/model.md sections 5 and 7).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "quadtune/problems/fitness.h"
#include "quadtune/problems/quadrotor_simulation.h"

namespace quadtune {
namespace {
namespace ad {

// value + derivative * epsilon, epsilon^2 = 0.
struct Dual {
  double v = 0.0;
  double d = 0.0;
  constexpr Dual() = default;
  constexpr Dual(double value, double derivative = 0.0) : v(value), d(derivative) {}  // NOLINT
};

constexpr Dual operator+(const Dual& a, const Dual& b) {
  return {a.v + b.v, a.d + b.d};
}
constexpr Dual operator-(const Dual& a, const Dual& b) {
  return {a.v - b.v, a.d - b.d};
}
constexpr Dual operator*(const Dual& a, const Dual& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d};
}
constexpr Dual operator/(const Dual& a, const Dual& b) {
  return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)};
}
constexpr Dual operator-(const Dual& a) {
  return {-a.v, -a.d};
}
// Mixed with double on either side, without building a Dual for the constant.
constexpr Dual operator+(const Dual& a, double b) {
  return {a.v + b, a.d};
}
constexpr Dual operator+(double a, const Dual& b) {
  return {a + b.v, b.d};
}
constexpr Dual operator-(const Dual& a, double b) {
  return {a.v - b, a.d};
}
constexpr Dual operator-(double a, const Dual& b) {
  return {a - b.v, -b.d};
}
constexpr Dual operator*(const Dual& a, double b) {
  return {a.v * b, a.d * b};
}
constexpr Dual operator*(double a, const Dual& b) {
  return {a * b.v, a * b.d};
}
constexpr Dual operator/(const Dual& a, double b) {
  return {a.v / b, a.d / b};
}
constexpr Dual operator/(double a, const Dual& b) {
  return {a / b.v, -a * b.d / (b.v * b.v)};
}

// Found by argument-dependent lookup from the templated code's unqualified calls.
Dual sin(const Dual& a) {
  return {std::sin(a.v), a.d * std::cos(a.v)};
}
Dual cos(const Dual& a) {
  return {std::cos(a.v), -a.d * std::sin(a.v)};
}
Dual sqrt(const Dual& a) {
  const double r = std::sqrt(a.v);
  // sqrt(max(W^2, 0)) of a stopped rotor is a constant 0 (d = 0): keep its derivative 0.
  return {r, a.d == 0.0 ? 0.0 : a.d / (2.0 * r)};
}
// Select by value and return the whole operand, as min/max of a Jet do.
Dual fmin(const Dual& a, const Dual& b) {
  return b.v < a.v ? b : a;
}
Dual fmax(const Dual& a, const Dual& b) {
  return b.v > a.v ? b : a;
}

}  // namespace ad

using ad::Dual;

}  // namespace

template <>
struct ScalarTraits<Dual> {
  static double value(const Dual& x) { return x.v; }
};

namespace {

TEST(DualScalar, ArithmeticRules) {
  const Dual x(3.0, 1.0);
  const Dual f = (x * x + 2.0 * x - 1.0) / (x - 1.0);  // (x^2 + 2x - 1)/(x - 1)
  EXPECT_DOUBLE_EQ(f.v, 14.0 / 2.0);
  EXPECT_DOUBLE_EQ(f.d, ((2.0 * 3 + 2) * 2.0 - 14.0) / 4.0);
  EXPECT_DOUBLE_EQ(sqrt(x).d, 0.5 / std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(sin(x).d, std::cos(3.0));
  EXPECT_EQ(fmax(x, Dual(5.0)).d, 0.0);
  EXPECT_EQ(fmin(x, Dual(5.0)).d, 1.0);
  EXPECT_EQ(clamp_symmetric(x, 1.0).v, 1.0);
  EXPECT_EQ(clamp_symmetric(x, 1.0).d, 0.0);
  EXPECT_EQ(clamp_symmetric(Dual(0.5, 1.0), 1.0).d, 1.0);
}

const ModelSettings& default_settings() {
  static const ModelSettings s;
  return s;
}

// J = J_x + J_y + J_z + J_psi and its derivative along gain `index` of the shared layout (seeded
// dk_index = 1, so J.d is dJ/dk_index through both loops that share it).
Dual dual_joint_j(const ReferenceTable& table, int index) {
  std::vector<Dual> k(kPaperGains.begin(), kPaperGains.end());
  k[static_cast<std::size_t>(index)].d = 1.0;
  const auto run = simulate_quadrotor<Dual>(
      default_settings(), table, expand_gains(GainLayout::kShared12, std::span<const Dual>(k)));
  EXPECT_FALSE(run.diverged);
  EXPECT_EQ(run.rmse.size(), static_cast<std::size_t>(kLoopCount));
  Dual j(0.0);
  for (int loop : kJointFitnessLoops) j = j + run.rmse[static_cast<std::size_t>(loop)];
  return j;
}

double joint_j(const ReferenceTable& table, const std::vector<double>& k) {
  const auto run = simulate_quadrotor(
      default_settings(), table, expand_gains(GainLayout::kShared12, std::span<const double>(k)));
  EXPECT_FALSE(run.diverged);
  return fitness(run, kJointFitnessLoops, default_settings().divergence_penalty);
}

// Central difference of the double path along gain `index`, step `relative_step` * k_index.
double central_difference(const ReferenceTable& table, int index, double relative_step) {
  const std::vector<double> k0(kPaperGains.begin(), kPaperGains.end());
  const auto i = static_cast<std::size_t>(index);
  const double h = relative_step * k0[i];
  std::vector<double> up = k0, down = k0;
  up[i] += h;
  down[i] -= h;
  return (joint_j(table, up) - joint_j(table, down)) / (2.0 * h);
}

const ReferenceTable& step_table() {
  static const ReferenceTable t(make_scenario("step"), default_settings().plant.prefilter,
                                default_settings().plant.dt);
  return t;
}

class DualGradientStep : public ::testing::TestWithParam<int> {};

// The `step` scenario with the paper's gains (docs/model.md section 8).
//
// There the tilt limit binds (phi_d or theta_d sits at pi/4 on about 3000 of the 10001 nodes, see
// TiltLimitBindsOnStep). Which RK4 stages are clamped changes with the gains, so J(k) is only
// piecewise smooth: measured, a central difference at a relative step of 1e-4 or 1e-5 straddles
// kinks and differs from the dual derivative by up to 4e-4 for Kp_phitheta and Kd_phitheta. At a
// step of 1e-6 it stays on one smooth piece and the two agree to 1e-9 (5e-8 for Kp_z, whose
// derivative is smaller, so the rounding of J weighs more).
TEST_P(DualGradientStep, MatchesDoublePathAndFiniteDifference) {
  const int index = GetParam();
  const Dual j = dual_joint_j(step_table(), index);

  // The value part does the double path's arithmetic, operation for operation. It is
  // bit-identical without -march=native; with it, GCC 12's SLP vectorizer packs the dual's
  // arithmetic differently and the last bits may move, so the comparison allows 1e-14.
  const double plain = joint_j(step_table(), {kPaperGains.begin(), kPaperGains.end()});
  EXPECT_NEAR(j.v, plain, 1e-14 * plain);
  EXPECT_NEAR(j.v, 0.436295, 1e-4 * 0.436295);

  const double fd = central_difference(step_table(), index, 1e-6);
  ASSERT_TRUE(std::isfinite(j.d));
  EXPECT_GT(std::abs(j.d), 1e-4);  // a real sensitivity, not a vanishing one
  EXPECT_NEAR(j.d, fd, 1e-6 * std::abs(fd)) << "dJ/dk[" << index << "]";
}

TEST(DualGradientStepSetup, TiltLimitBindsOnStep) {
  const double limit = default_settings().pid.tilt_limit;
  long clamped = 0;
  simulate_quadrotor(
      default_settings(), step_table(),
      expand_gains(GainLayout::kShared12, std::span<const double>(kPaperGains)),
      [&](long, double, const auto&, const auto& e, const FilteredReference&) {
        if (std::abs(e.control.phi_command) == limit || std::abs(e.control.theta_command) == limit)
          ++clamped;
      });
  EXPECT_GT(clamped, 1000);
}

// Kp_xy, Kp_z, Kp_phitheta, Kd_phitheta.
INSTANTIATE_TEST_SUITE_P(Gains, DualGradientStep, ::testing::Values(0, 3, 6, 8));

// A 5 cm step in x and y: the attitude commands stay below 0.21 rad, the tilt limit never binds,
// J is smooth in the gains, and the central difference converges as h^2 onto the dual derivative.
const ReferenceTable& small_step_table() {
  static const ReferenceTable t(
      Trajectory::constant("small-step", {0.05, 0.05, 1.0, std::numbers::pi / 6}, 10.0),
      default_settings().plant.prefilter, default_settings().plant.dt);
  return t;
}

TEST(DualGradientSmoothSetup, TiltLimitNeverBinds) {
  double max_command = 0.0;
  simulate_quadrotor(default_settings(), small_step_table(),
                     expand_gains(GainLayout::kShared12, std::span<const double>(kPaperGains)),
                     [&](long, double, const auto&, const auto& e, const FilteredReference&) {
                       max_command = std::max({max_command, std::abs(e.control.phi_command),
                                               std::abs(e.control.theta_command)});
                     });
  EXPECT_GT(max_command, 0.05);
  EXPECT_LT(max_command, 0.5 * default_settings().pid.tilt_limit);
}

class DualGradientSmooth : public ::testing::TestWithParam<int> {};

// Every one of the 12 gains, at a relative step of 1e-5: measured agreement 3e-8 or better.
TEST_P(DualGradientSmooth, MatchesFiniteDifference) {
  const int index = GetParam();
  const Dual j = dual_joint_j(small_step_table(), index);
  const double plain = joint_j(small_step_table(), {kPaperGains.begin(), kPaperGains.end()});
  EXPECT_NEAR(j.v, plain, 1e-14 * plain);
  const double fd = central_difference(small_step_table(), index, 1e-5);
  ASSERT_TRUE(std::isfinite(j.d));
  EXPECT_GT(std::abs(j.d), 1e-6);
  EXPECT_NEAR(j.d, fd, 1e-6 * std::abs(fd)) << "dJ/dk[" << index << "]";
}

INSTANTIATE_TEST_SUITE_P(AllGains, DualGradientSmooth, ::testing::Range(0, 12));

}  // namespace
}  // namespace quadtune
