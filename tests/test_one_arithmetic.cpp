// One arithmetic (docs/design.md section 5.3): a candidate's J is the same double, to the last bit,
// however it is evaluated: alone on the scalar path, in a batch in any lane beside any companions,
// from any thread, nominal and under every realism setting of docs/model.md section 9, for the
// batch objective of every quadrotor problem. The scalar path and the SIMD lanes run the same
// floating-point operations (plant/sincos.h), so EXPECT_EQ on doubles, never a tolerance. It holds
// at any lane count: nothing here assumes the 8 lanes of AVX-512.

#include <gtest/gtest.h>

#include <cctype>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "quadtune/plant/simd.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/problems/quadrotor_batch.h"

namespace quadtune {
namespace {

using Batch = xsimd::batch<double>;
constexpr std::size_t kLanes = Batch::size;

std::uint64_t bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

// The lanes' sin and cos are the scalar path's, bit for bit, for every angle: small ones, every
// quadrant of the reduction, the C library's range beyond it, infinities and NaN, and mixed in
// one batch.
TEST(OneArithmetic, LanesSinCosAreTheScalarOnes) {
  std::mt19937_64 random(3);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> special = {0.0,
                                 -0.0,
                                 1e-300,
                                 -4.9e-324,
                                 std::numbers::pi / 4,
                                 std::nextafter(std::numbers::pi / 4, 1.0),
                                 -std::numbers::pi / 4,
                                 0.75 * std::numbers::pi,
                                 std::numbers::pi,
                                 -std::numbers::pi / 2,
                                 sincos_library_beyond,
                                 std::nextafter(sincos_library_beyond, inf),
                                 -sincos_library_beyond,
                                 1e6,
                                 -1e300,
                                 inf,
                                 -inf,
                                 std::numeric_limits<double>::quiet_NaN()};
  std::vector<double> angles = special;
  for (double range : {std::numbers::pi / 4, 3.0, 100.0, 2.0 * sincos_library_beyond})
    for (int i = 0; i < 4000; ++i)
      angles.push_back(std::uniform_real_distribution<double>(-range, range)(random));
  // Batches of neighbours, and batches mixing one special angle into small ones.
  for (std::size_t first = 0; first + kLanes <= angles.size(); first += kLanes / 2 + 1) {
    std::array<double, kLanes> x;
    for (std::size_t lane = 0; lane < kLanes; ++lane) x[lane] = angles[first + lane];
    if (first % 3 == 0) x[first % kLanes] = special[first % special.size()];
    Batch sin_x, cos_x;
    SinCos<Batch>::of(Batch::load_unaligned(x.data()), sin_x, cos_x);
    for (std::size_t lane = 0; lane < kLanes; ++lane) {
      double s = 0.0, c = 0.0;
      SinCos<double>::of(x[lane], s, c);
      ASSERT_EQ(bits(sin_x.get(lane)), bits(s)) << "sin " << x[lane] << " in lane " << lane;
      ASSERT_EQ(bits(cos_x.get(lane)), bits(c)) << "cos " << x[lane] << " in lane " << lane;
    }
  }
}

ModelSettings with(std::initializer_list<const char*> assignments) {
  ModelSettings s;
  for (const char* a : assignments) apply_setting_assignment(s, a);
  EXPECT_EQ(validate(s), "");
  return s;
}

// `count` points of `problem`: every third one is meant to diverge (in turn: every gain so large
// that the thrust or a torque overflows, every gain -100, the paper's gains with a negative
// attitude Kp), every third one is near the paper's gains, and the others are drawn in the whole
// box, where some fail too.
std::vector<double> points_of(const QuadrotorTuningProblem& problem, std::size_t count,
                              std::uint64_t seed) {
  std::mt19937_64 random(seed);
  const std::vector<double> paper = problem.paper_point();
  std::vector<double> coordinates;
  for (std::size_t i = 0; i < count; ++i) {
    std::vector<double> k(problem.dimension());
    for (std::size_t j = 0; j < k.size(); ++j)
      k[j] = std::uniform_real_distribution<double>(problem.lower_bounds()[j],
                                                    problem.upper_bounds()[j])(random);
    if (i % 9 == 0) {
      std::fill(k.begin(), k.end(), 1e300);
    } else if (i % 9 == 3) {
      std::fill(k.begin(), k.end(), -100.0);
    } else if (i % 9 == 6) {
      k = paper;
      const std::vector<std::string> names = gain_names(problem.definition().layout);
      const std::vector<int>& tuned = problem.definition().tuned_gains;
      for (std::size_t j = 0; j < k.size(); ++j)
        if (names[static_cast<std::size_t>(tuned[j])].starts_with("Kp_phi")) k[j] = -5.0;
    } else if (i % 3 == 1) {  // near the paper's gains, where most survive
      for (std::size_t j = 0; j < k.size(); ++j)
        k[j] = paper[j] * std::uniform_real_distribution<double>(0.5, 1.5)(random);
    }
    coordinates.insert(coordinates.end(), k.begin(), k.end());
  }
  return coordinates;
}

std::vector<double> batch_values(const Problem& problem, const std::vector<double>& coordinates) {
  const PointSet points{coordinates, problem.dimension()};
  std::vector<double> values(points.size(), std::numeric_limits<double>::quiet_NaN());
  problem.batch_objective(points, values);
  return values;
}

// Every point's J through the batch objective equals the scalar objective's: in the given order,
// reversed and rotated (each point in other lanes beside other companions), alone, and with the
// batch split over two threads.
void expect_one_arithmetic(const std::string& name, ModelSettings settings) {
  // loop:position tunes only what the tilt limit bounds (phi_d, theta_d within pi/4), so none of
  // its points reaches the default divergence angle of 1.5 rad; at 0.7 rad its wild ones diverge.
  if (name == "loop:position") settings.plant.divergence_angle = 0.7;
  const auto quadrotor =
      std::make_shared<const QuadrotorTuningProblem>(make_quadrotor_problem(name, settings));
  const Problem problem = as_generic_problem(quadrotor);
  const std::size_t count = 2 * kLanes + 3;  // full groups and a partial one
  const std::vector<double> coordinates = points_of(*quadrotor, count, count + name.size());
  const std::size_t n = quadrotor->dimension();
  std::vector<double> scalar(count);
  std::size_t diverged = 0;
  for (std::size_t i = 0; i < count; ++i) {
    scalar[i] = problem.objective(std::span<const double>(coordinates).subspan(i * n, n));
    diverged += scalar[i] >= settings.divergence_penalty;
  }
  // With the rotors' limits (saturated or lagged), altitude and yaw gains alone cannot make a
  // flight diverge: the thrust and the yaw torque stay bounded and the attitude is the paper's.
  const bool bounded_rotors =
      settings.plant.realism.lagged() || settings.plant.rotor_model == RotorModel::kSaturated;
  if (!(bounded_rotors && (name == "loop:altitude" || name == "loop:yaw"))) {
    EXPECT_GE(diverged, 2u) << name;
  }
  EXPECT_LT(diverged, count) << name;

  const std::vector<double> in_order = batch_values(problem, coordinates);
  for (std::size_t shift : {std::size_t{1}, kLanes / 2 + 1}) {
    // Point i moves to position (i + shift) mod count, reversed: other lanes, other companions.
    std::vector<double> moved(coordinates.size());
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t to = count - 1 - (i + shift) % count;
      std::copy_n(coordinates.begin() + static_cast<std::ptrdiff_t>(i * n), n,
                  moved.begin() + static_cast<std::ptrdiff_t>(to * n));
    }
    const std::vector<double> values = batch_values(problem, moved);
    for (std::size_t i = 0; i < count; ++i)
      EXPECT_EQ(values[count - 1 - (i + shift) % count], scalar[i])
          << name << " point " << i << " moved by " << shift;
  }
  for (std::size_t i = 0; i < count; ++i)
    EXPECT_EQ(in_order[i], scalar[i]) << name << " point " << i;
  for (std::size_t i : {std::size_t{0}, count - 1}) {
    const std::vector<double> alone(coordinates.begin() + static_cast<std::ptrdiff_t>(i * n),
                                    coordinates.begin() + static_cast<std::ptrdiff_t>((i + 1) * n));
    EXPECT_EQ(batch_values(problem, alone)[0], scalar[i]) << name << " point " << i << " alone";
  }
  // Two threads at once, each with part of the points.
  const std::size_t half = (count / 2) * n;
  std::vector<double> first, second;
  std::thread other([&] {
    first = batch_values(
        problem, std::vector<double>(coordinates.begin(),
                                     coordinates.begin() + static_cast<std::ptrdiff_t>(half)));
  });
  second = batch_values(problem,
                        std::vector<double>(coordinates.begin() + static_cast<std::ptrdiff_t>(half),
                                            coordinates.end()));
  other.join();
  first.insert(first.end(), second.begin(), second.end());
  EXPECT_EQ(first, scalar) << name << " on two threads";
}

// Every quadrotor problem, nominal and with every section-9 setting on at once.
class EveryProblem : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryProblem, BatchIsTheScalarPathBitForBit) {
  expect_one_arithmetic(GetParam(), ModelSettings{});
}

// Every section-9 setting on at once, the effort term included.
ModelSettings every_realism_setting() {
  return with({"motor_tau=0.025", "control_rate=500", "control_delay=0.004", "noise_position=5e-3",
               "noise_velocity=1e-2", "noise_angle=1e-3", "noise_rate=1e-2", "drag=0.15",
               "wind_speed=3", "wind_direction=0.5", "turbulence=moderate", "mass_scale=1.1",
               "Ixx_scale=0.9", "Iyy_scale=1.1", "Izz_scale=1.05", "thrust_scale=0.95",
               "torque_scale=1.05", "effort_weight=0.1"});
}

TEST_P(EveryProblem, BatchIsTheScalarPathBitForBitUnderRealism) {
  expect_one_arithmetic(GetParam(), every_realism_setting());
}

std::vector<std::string> quadrotor_problem_names() {
  std::vector<std::string> names;
  for (const TuningProblemDefinition& d : quadrotor_problem_definitions()) names.push_back(d.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Quadrotor, EveryProblem, ::testing::ValuesIn(quadrotor_problem_names()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

// The index of the first value whose bits differ, or -1.
long first_difference(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size()) return 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (bits(a[i]) != bits(b[i])) return static_cast<long>(i);
  return -1;
}

// The residual form through the lanes (Problem::batch_residuals: what `ceres` evaluates its
// difference Jacobians' stencils and its trial points with) is the scalar path's residuals bit for
// bit: every residual (a diverged flight's samples from its failing step on left as they were on
// both), the objective and the validity, with the residuals one point after another and
// interleaved as the columns of a Jacobian are, in other lanes beside other companions, and
// alone. The objective is the scalar objective's too.
void expect_residuals_one_arithmetic(const std::string& name, const ModelSettings& settings,
                                     std::size_t count) {
  const auto quadrotor =
      std::make_shared<const QuadrotorTuningProblem>(make_quadrotor_problem(name, settings));
  const Problem problem = as_generic_problem(quadrotor);
  ASSERT_TRUE(problem.batch_residuals);
  const std::vector<double> coordinates = points_of(*quadrotor, count, 7 * count + name.size());
  const std::size_t n = problem.dimension(), m = problem.residual_count;
  constexpr double kUntouched = 0.75;
  std::vector<double> scalar(count * m, kUntouched);
  std::vector<ResidualOutcome> scalar_outcomes(count);
  std::size_t invalid = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::span<const double> x = std::span<const double>(coordinates).subspan(i * n, n);
    scalar_outcomes[i].valid = problem.residuals(x, std::span<double>(scalar).subspan(i * m, m),
                                                 scalar_outcomes[i].objective);
    EXPECT_EQ(scalar_outcomes[i].objective, problem.objective(x)) << name << " point " << i;
    invalid += !scalar_outcomes[i].valid;
  }
  EXPECT_GE(invalid, 1u) << name;
  EXPECT_LT(invalid, count) << name;

  // Point order[k] at position k; interleaved: residual r of position k at r * count + k; mixed:
  // the even positions' residuals contiguous, the odd ones' interleaved in a buffer of their own
  // (a trial point beside a Jacobian's columns).
  enum class Targets { kContiguous, kInterleaved, kMixed };
  auto check = [&](const std::vector<std::size_t>& order, Targets layout, const char* how) {
    const std::size_t points = order.size();
    std::vector<double> moved;
    for (std::size_t i : order)
      moved.insert(moved.end(), coordinates.begin() + static_cast<std::ptrdiff_t>(i * n),
                   coordinates.begin() + static_cast<std::ptrdiff_t>((i + 1) * n));
    std::vector<double> out(points * m, kUntouched), columns(points * m, kUntouched);
    auto interleaved = [&](std::size_t k) {
      return layout == Targets::kInterleaved || (layout == Targets::kMixed && k % 2 == 1);
    };
    std::vector<ResidualTarget> targets;
    for (std::size_t k = 0; k < points; ++k)
      targets.push_back(interleaved(k) ? ResidualTarget{columns.data() + k, points}
                                       : ResidualTarget{out.data() + k * m, 1});
    std::vector<ResidualOutcome> outcomes(points);
    problem.batch_residuals(PointSet{moved, n}, targets, outcomes);
    std::vector<double> own(m);
    for (std::size_t k = 0; k < points; ++k) {
      const std::size_t i = order[k];
      for (std::size_t r = 0; r < m; ++r)
        own[r] = interleaved(k) ? columns[r * points + k] : out[k * m + r];
      EXPECT_EQ(outcomes[k].valid, scalar_outcomes[i].valid) << name << " point " << i << how;
      EXPECT_EQ(bits(outcomes[k].objective), bits(scalar_outcomes[i].objective))
          << name << " point " << i << how;
      EXPECT_EQ(first_difference(own, std::span<const double>(scalar).subspan(i * m, m)), -1)
          << name << " point " << i << how << ": the first residual that differs";
    }
  };
  std::vector<std::size_t> in_order(count), reversed(count);
  for (std::size_t i = 0; i < count; ++i) {
    in_order[i] = i;
    reversed[i] = count - 1 - (i + 2) % count;
  }
  check(in_order, Targets::kContiguous, " in order");
  check(reversed, Targets::kInterleaved, " reversed and interleaved");
  check(in_order, Targets::kMixed, " in order, contiguous and interleaved mixed");
  check({count - 1}, Targets::kContiguous, " alone");
  check({1, 0, 2}, Targets::kInterleaved, " with two companions");
  // A robust problem: one pass per flight.
  check({5, 4, 3, 2, 1, 0}, Targets::kContiguous, " six together");
}

class ResidualProblems : public ::testing::TestWithParam<std::string> {};

TEST_P(ResidualProblems, BatchResidualsAreTheScalarPathBitForBit) {
  expect_residuals_one_arithmetic(GetParam(), ModelSettings{},
                                  GetParam() == "step" ? 2 * kLanes + 3 : kLanes + 3);
}

TEST_P(ResidualProblems, BatchResidualsAreTheScalarPathBitForBitUnderRealism) {
  expect_residuals_one_arithmetic(GetParam(), every_realism_setting(),
                                  GetParam() == "step" ? 2 * kLanes + 3 : kLanes + 3);
}

INSTANTIATE_TEST_SUITE_P(Quadrotor, ResidualProblems,
                         ::testing::Values("step", "robust:step+climb"), [](const auto& info) {
                           return info.param == "step" ? std::string("step")
                                                       : std::string("robust_step_climb");
                         });

// Each section-9 setting alone on `step` (each takes its own code: lagged rotors, the sampled
// controller with and without delay, noise on a continuous controller, drag with turbulence, the
// model error, the effort term, the saturated rotor model).
class EveryRealismSetting
    : public ::testing::TestWithParam<std::pair<const char*, std::vector<const char*>>> {};

TEST_P(EveryRealismSetting, BatchIsTheScalarPathBitForBit) {
  ModelSettings s;
  for (const char* a : GetParam().second) apply_setting_assignment(s, a);
  ASSERT_EQ(validate(s), "");
  expect_one_arithmetic("step", s);
}

INSTANTIATE_TEST_SUITE_P(
    Step, EveryRealismSetting,
    ::testing::Values(
        std::pair<const char*, std::vector<const char*>>{"motor_lag", {"motor_tau=0.02"}},
        std::pair<const char*, std::vector<const char*>>{"sampled", {"control_rate=250"}},
        std::pair<const char*, std::vector<const char*>>{
            "sampled_delayed", {"control_rate=500", "control_delay=0.006"}},
        std::pair<const char*, std::vector<const char*>>{
            "noise", {"noise_position=1e-2", "noise_angle=2e-3", "noise_rate=1e-2"}},
        std::pair<const char*, std::vector<const char*>>{
            "wind", {"drag=0.15", "wind_speed=4", "turbulence=moderate"}},
        std::pair<const char*, std::vector<const char*>>{
            "model_error", {"mass_scale=0.9", "Izz_scale=1.2", "thrust_scale=1.05"}},
        std::pair<const char*, std::vector<const char*>>{"effort", {"effort_weight=0.5"}},
        std::pair<const char*, std::vector<const char*>>{"saturated", {"rotor_model=saturated"}}),
    [](const auto& info) { return std::string(info.param.first); });

}  // namespace
}  // namespace quadtune
