// Physical invariants of the plant (docs/model.md sections 1, 2) and of the closed loop (section
// 5).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <span>

#include "quadtune/plant/dynamics.h"
#include "quadtune/plant/rk4.h"
#include "quadtune/plant/rotor.h"
#include "quadtune/problems/quadrotor_simulation.h"

namespace quadtune {
namespace {

constexpr double kPi = std::numbers::pi;

LoopGains<double> shared_gains(std::span<const double> k) {
  return expand_gains(GainLayout::kShared12, k);
}

// Section 5: all states start at zero. With zero references and zero gains the controller only
// supplies the gravity compensation m g (section 4), which balances the weight exactly, so the
// vehicle never leaves the origin: every one of the 18 closed-loop states stays exactly 0.
TEST(Physics, ZeroReferenceZeroGainsStaysExactlyAtRest) {
  const ModelSettings settings;
  ASSERT_TRUE(settings.pid.gravity_compensation);
  const ReferenceTable table(Trajectory::constant("rest", {0.0, 0.0, 0.0, 0.0}, 10.0),
                             settings.plant.prefilter, settings.plant.dt);
  const std::array<double, 12> zero{};
  long nodes = 0;
  long nonzero = 0;
  double max_abs_u1_error = 0.0;
  const double weight = settings.plant.parameters.mass * settings.plant.parameters.gravity;
  const auto run = simulate_quadrotor(
      settings, table, shared_gains(zero),
      [&](long, double, const auto& y, const auto& e, const FilteredReference&) {
        ++nodes;
        for (double v : y)
          if (v != 0.0) ++nonzero;
        if (e.body.u2 != 0.0 || e.body.u3 != 0.0 || e.body.u4 != 0.0) ++nonzero;
        max_abs_u1_error = std::max(max_abs_u1_error, std::abs(e.body.u1 - weight));
      });
  ASSERT_FALSE(run.diverged);
  EXPECT_EQ(run.steps, 10000);
  EXPECT_EQ(nodes, run.steps + 1);  // node 0 and every step
  EXPECT_EQ(nonzero, 0);
  EXPECT_LE(max_abs_u1_error, 1e-15 * weight);
  for (double j : run.rmse) EXPECT_EQ(j, 0.0);
}

// Eq. (1) with u1 = 0 and level attitude: free fall, z'' = -g. RK4 is exact on the quadratic
// z(t) = -g t^2 / 2, so the numbers agree to rounding.
TEST(Physics, ThrustCutFallsFreelyAtG) {
  const QuadrotorParameters p;
  const PlantConstants c(p);
  const BodyInputs<double> off{0.0, 0.0, 0.0, 0.0, 0.0};
  auto rhs = [&](const PlantState<double>& y, PlantState<double>& dy) {
    const auto trig = AttitudeTrig<double>::from_angles(y[kPhi], y[kTheta], y[kPsi]);
    plant_derivative(c, y.data(), trig, off, dy.data());
  };
  PlantState<double> y{};
  y[kX] = 0.3;
  y[kY] = -0.2;
  y[kPsi] = 0.4;  // a yaw angle does not tilt the thrust axis
  const double dt = 1e-3;
  PlantState<double> k1;
  for (long n = 1; n <= 2000; ++n) {
    rhs(y, k1);
    rk4_advance(y, k1, dt,
                [&](int, const PlantState<double>& ys, PlantState<double>& k) { rhs(ys, k); });
    if (n % 500 != 0) continue;
    const double t = static_cast<double>(n) * dt;
    const double z = -0.5 * p.gravity * t * t;
    const double vz = -p.gravity * t;
    EXPECT_NEAR(y[kZ], z, 1e-12 * std::abs(z)) << "t = " << t;
    EXPECT_NEAR(y[kVz], vz, 1e-12 * std::abs(vz)) << "t = " << t;
  }
  EXPECT_EQ(y[kX], 0.3);
  EXPECT_EQ(y[kY], -0.2);
  EXPECT_EQ(y[kVx], 0.0);
  EXPECT_EQ(y[kVy], 0.0);
  EXPECT_EQ(y[kPhi], 0.0);
  EXPECT_EQ(y[kTheta], 0.0);
  EXPECT_EQ(y[kPsi], 0.4);
}

// Eq. (3) and its inverse: unmix(mix(W^2)) = W^2 and mix(unmix(u)) = u.
TEST(Physics, MixerInverseRoundTrips) {
  const QuadrotorParameters p;
  std::mt19937_64 rng(20240607);
  std::uniform_real_distribution<double> speed2(1e3, 1.6e5);  // inside (0, W_max^2]
  for (int trial = 0; trial < 200; ++trial) {
    const RotorSpeedsSquared<double> w2{speed2(rng), speed2(rng), speed2(rng), speed2(rng)};
    const auto u = mix(p, w2);
    const auto back = unmix(p, u[0], u[1], u[2], u[3]);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(back[i], w2[i], 1e-12 * w2[i]) << "trial " << trial;
  }
  std::uniform_real_distribution<double> thrust(1.0, 20.0), torque(-0.5, 0.5), drag(-0.02, 0.02);
  for (int trial = 0; trial < 200; ++trial) {
    const std::array<double, 4> u{thrust(rng), torque(rng), torque(rng), drag(rng)};
    const auto w2 = unmix(p, u[0], u[1], u[2], u[3]);
    const auto back = mix(p, w2);
    // The errors scale with the total thrust, from which u2..u4 are differences.
    const double scale = 1e-12 * u[0];
    EXPECT_NEAR(back[0], u[0], scale);
    EXPECT_NEAR(back[1], u[1], scale);
    EXPECT_NEAR(back[2], u[2], scale);
    EXPECT_NEAR(back[3], u[3], scale * p.drag_factor / p.thrust_factor);
  }
}

// Equal rotor speeds: pure thrust 4 b W^2, no torque, and Wr = 0 (eq. 3, 4). The hover speed
// sqrt(m g / 4 b) is about 213 rad/s (docs/model.md section 1).
TEST(Physics, EqualSpeedsGivePureThrust) {
  const QuadrotorParameters p;
  const double w = 213.0;
  const RotorSpeedsSquared<double> w2{w * w, w * w, w * w, w * w};
  const auto u = mix(p, w2);
  EXPECT_NEAR(u[0], 4.0 * p.thrust_factor * w * w, 1e-15 * u[0]);
  EXPECT_EQ(u[1], 0.0);
  EXPECT_EQ(u[2], 0.0);
  EXPECT_EQ(u[3], 0.0);
  EXPECT_EQ(rotor_speed_sum(w2), 0.0);

  const auto hover = unmix(p, p.mass * p.gravity, 0.0, 0.0, 0.0);
  for (double s : hover) {
    EXPECT_DOUBLE_EQ(s, hover[0]);
    EXPECT_NEAR(std::sqrt(s), 213.4, 0.1);
  }
  // Wr = W1 - W2 + W3 - W4 with a sign per rotor.
  EXPECT_DOUBLE_EQ(rotor_speed_sum<double>({100.0, 4.0, 9.0, 1.0}), 10.0 - 2.0 + 3.0 - 1.0);
  // Negative squared speeds count as stopped rotors.
  EXPECT_DOUBLE_EQ(rotor_speed_sum<double>({-5.0, 4.0, -1.0, 1.0}), -2.0 - 1.0);
}

// Eq. (1): the gyroscopic terms -Jr Wr theta' / Ixx and +Jr Wr phi' / Iyy vanish with the rates.
TEST(Physics, GyroscopicTermsVanishWithoutRollPitchRates) {
  const QuadrotorParameters p;
  const PlantConstants c(p);
  PlantState<double> x{};
  x[kPhi] = 0.1;
  x[kTheta] = -0.2;
  x[kPsi] = 0.7;
  x[kPsiRate] = 2.0;
  const auto trig = AttitudeTrig<double>::from_angles(x[kPhi], x[kTheta], x[kPsi]);
  const BodyInputs<double> slow{6.0, 0.1, -0.2, 0.01, -30.0};
  const BodyInputs<double> fast{6.0, 0.1, -0.2, 0.01, 900.0};
  auto derivative = [&](const BodyInputs<double>& in) {
    PlantState<double> dx;
    plant_derivative(c, x.data(), trig, in, dx.data());
    return dx;
  };
  PlantState<double> a = derivative(slow), b = derivative(fast);
  EXPECT_EQ(a[kPhiRate], b[kPhiRate]);
  EXPECT_EQ(a[kThetaRate], b[kThetaRate]);
  EXPECT_EQ(a[kPsiRate], b[kPsiRate]);

  const double delta_wr = fast.rotor_speed_sum - slow.rotor_speed_sum;
  // A roll rate couples Wr into the pitch acceleration: + Jr Wr phi' / Iyy.
  x[kPhiRate] = 0.3;
  a = derivative(slow);
  b = derivative(fast);
  EXPECT_EQ(a[kPhiRate], b[kPhiRate]);
  const double pitch = p.Jr * delta_wr * 0.3 / p.Iyy;
  EXPECT_NEAR(b[kThetaRate] - a[kThetaRate], pitch, 1e-12 * std::abs(pitch));
  // A pitch rate couples it into the roll acceleration: - Jr Wr theta' / Ixx.
  x[kPhiRate] = 0.0;
  x[kThetaRate] = 0.3;
  a = derivative(slow);
  b = derivative(fast);
  EXPECT_EQ(a[kThetaRate], b[kThetaRate]);
  const double roll = -p.Jr * delta_wr * 0.3 / p.Ixx;
  EXPECT_NEAR(b[kPhiRate] - a[kPhiRate], roll, 1e-12 * std::abs(roll));
}

// A yaw command alone: u4 turns the body about its thrust axis, which stays vertical, so with
// x_d = y_d = z_d = 0 nothing but psi moves. Exact zeros at every node (sections 2, 4).
TEST(Physics, YawOnlyCommandMovesNoPosition) {
  const ModelSettings settings;
  const ReferenceTable table(Trajectory::constant("yaw", {0.0, 0.0, 0.0, kPi / 6}, 10.0),
                             settings.plant.prefilter, settings.plant.dt);
  long moved = 0;
  double psi_end = 0.0;
  double max_psi = 0.0;
  const auto run = simulate_quadrotor(
      settings, table, shared_gains(kPaperGains),
      [&](long, double, const auto& y, const auto&, const FilteredReference&) {
        for (int i : {kX, kY, kZ, kVx, kVy, kVz, kPhi, kTheta, kPhiRate, kThetaRate})
          if (y[i] != 0.0) ++moved;
        psi_end = y[kPsi];
        max_psi = std::max(max_psi, y[kPsi]);
      });
  ASSERT_FALSE(run.diverged);
  EXPECT_EQ(moved, 0);
  EXPECT_GT(max_psi, 0.4);  // psi really moved
  EXPECT_NEAR(psi_end, kPi / 6, 1e-2);
  EXPECT_EQ(run.rmse[kLoopX], 0.0);
  EXPECT_EQ(run.rmse[kLoopZ], 0.0);
  EXPECT_EQ(run.rmse[kLoopPhi], 0.0);
  EXPECT_GT(run.rmse[kLoopPsi], 0.0);
}

// Section 2, rotor model `saturated`: W_i^2 clamped to [0, W_max^2], u recomputed from them.
TEST(Physics, SaturatedRotorModelClampsSquaredSpeeds) {
  const QuadrotorParameters p;
  const double w2_max = p.max_rotor_speed * p.max_rotor_speed;
  const RotorSpeedsSquared<double> wanted{2.0e5, -5.0e3, 5.0e4, 1.0e5};  // W1 too fast, W2 < 0
  const RotorSpeedsSquared<double> clamped{w2_max, 0.0, 5.0e4, 1.0e5};
  const auto u = mix(p, wanted);
  const auto expected = mix(p, clamped);
  const BodyInputs<double> body =
      apply_rotor_model(p, RotorModel::kSaturated, u[0], u[1], u[2], u[3]);
  const double scale = 1e-12 * expected[0];
  EXPECT_NEAR(body.u1, expected[0], scale);
  EXPECT_NEAR(body.u2, expected[1], scale);
  EXPECT_NEAR(body.u3, expected[2], scale);
  EXPECT_NEAR(body.u4, expected[3], scale * p.drag_factor / p.thrust_factor);
  EXPECT_LT(body.u1, u[0]);  // the clamp really cut the thrust
  EXPECT_NEAR(body.rotor_speed_sum, 400.0 - 0.0 + std::sqrt(5.0e4) - std::sqrt(1.0e5), 1e-9);

  // The ideal model passes the same command through untouched.
  const BodyInputs<double> ideal = apply_rotor_model(p, RotorModel::kIdeal, u[0], u[1], u[2], u[3]);
  EXPECT_EQ(ideal.u1, u[0]);
  EXPECT_EQ(ideal.u2, u[1]);
  EXPECT_EQ(ideal.u3, u[2]);
  EXPECT_EQ(ideal.u4, u[3]);

  // Inside the envelope, saturation changes nothing.
  const auto inside = mix(p, RotorSpeedsSquared<double>{4.0e4, 5.0e4, 3.0e4, 1.5e5});
  const BodyInputs<double> same =
      apply_rotor_model(p, RotorModel::kSaturated, inside[0], inside[1], inside[2], inside[3]);
  const double tol = 1e-12 * inside[0];
  EXPECT_NEAR(same.u1, inside[0], tol);
  EXPECT_NEAR(same.u2, inside[1], tol);
  EXPECT_NEAR(same.u3, inside[2], tol);
  EXPECT_NEAR(same.u4, inside[3], tol * p.drag_factor / p.thrust_factor);
}

// The saturated model is a setting of the closed loop. On `step` with the paper's gains the
// commanded squared speeds stay inside [0, W_max^2], so it reproduces the ideal run up to the
// rounding of unmix/mix; with W_max lowered to 230 rad/s (hover is about 213) the clamp binds and
// the run changes.
TEST(Physics, SaturatedRotorModelInTheClosedLoop) {
  const ModelSettings ideal;
  const ReferenceTable table(make_scenario("step"), ideal.plant.prefilter, ideal.plant.dt);
  const QuadrotorParameters& p = ideal.plant.parameters;
  double min_w2 = 1e300, max_w2 = 0.0;
  const auto a = simulate_quadrotor(
      ideal, table, shared_gains(kPaperGains),
      [&](long, double, const auto&, const auto& e, const FilteredReference&) {
        for (double w : unmix(p, e.control.u1, e.control.u2, e.control.u3, e.control.u4)) {
          min_w2 = std::min(min_w2, w);
          max_w2 = std::max(max_w2, w);
        }
      });
  ASSERT_FALSE(a.diverged);
  ASSERT_GT(min_w2, 0.0);
  ASSERT_LT(max_w2, p.max_rotor_speed * p.max_rotor_speed);

  ModelSettings saturated = ideal;
  saturated.plant.rotor_model = RotorModel::kSaturated;
  const auto b = simulate_quadrotor(saturated, table, shared_gains(kPaperGains));
  ASSERT_FALSE(b.diverged);
  for (int i = 0; i < kLoopCount; ++i) EXPECT_NEAR(b.rmse[i], a.rmse[i], 1e-9 * a.rmse[i]);

  // Peak commanded speed is about 329 rad/s: a 300 rad/s limit binds, and the vehicle, still
  // stable, tracks worse on every position loop.
  saturated.plant.parameters.max_rotor_speed = 300.0;
  ASSERT_GT(max_w2, 300.0 * 300.0);
  const auto c = simulate_quadrotor(saturated, table, shared_gains(kPaperGains));
  ASSERT_FALSE(c.diverged);
  for (int i : {kLoopX, kLoopY, kLoopZ}) EXPECT_GT(c.rmse[i], a.rmse[i] * 1.01);
}

}  // namespace
}  // namespace quadtune
