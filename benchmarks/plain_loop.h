#pragma once

// The plain reference loop: the quadrotor of docs/model.md sections 1-7 written as a plain scalar
// C++ loop, the cost that docs/design.md section 9 and docs/benchmarks.md measure quadtune against.
// One flight is the literal 38-state ODE of section 5 (12 plant states, 6 integrators, 20 prefilter
// states), classical RK4 with five right-hand sides per step (k1..k4, then one more at the state
// reached, for the fitness sample), std::sin and std::cos of every angle in every right-hand side,
// the equations' divisions as written. It shares no code with quadtune (only <cmath>), so it is
// also an independent check of the model: PlainLoop.ReproducesSectionEight, in
// tests/test_single_flight.cpp, holds it to section 8.

#include <array>
#include <cmath>
#include <cstring>
#include <numbers>

namespace quadtune::plain {

enum class Scenario { kStep, kFigure8, kHelix, kSquare };

// The scenario of that name, or false.
inline bool scenario_named(const char* name, Scenario& scenario) {
  const char* const names[] = {"step", "figure8", "helix", "square"};
  for (int i = 0; i < 4; ++i)
    if (std::strcmp(name, names[i]) == 0) {
      scenario = static_cast<Scenario>(i);
      return true;
    }
  return false;
}

// T, s (docs/model.md section 6).
inline double duration(Scenario s) {
  switch (s) {
    case Scenario::kStep:
      return 10.0;
    case Scenario::kFigure8:
      return 70.0;
    case Scenario::kHelix:
      return 60.0;
    default:
      return 80.0;
  }
}

// The raw references x_d, y_d, z_d, psi_d at t (docs/model.md section 6).
inline void raw_reference(Scenario s, double t, double r[4]) {
  constexpr double pi = std::numbers::pi;
  r[3] = pi / 6;
  switch (s) {
    case Scenario::kStep:
      r[0] = r[1] = r[2] = 1.0;
      return;
    case Scenario::kFigure8:
      r[0] = t < 30.0 ? 0.0 : std::cos(pi * t / 20.0);
      r[1] = t < 30.0 ? 0.0 : -std::sin(2.0 * pi * t / 20.0);
      r[2] = 4.0;
      return;
    case Scenario::kHelix:
      r[0] = t < 40.0 ? 0.0 : std::cos(2.0 * pi * t / 10.0);
      r[1] = t < 40.0 ? 0.0 : std::sin(2.0 * pi * t / 10.0);
      r[2] = t < 40.0 ? 0.0 : 0.1 * t;
      return;
    default:
      r[0] = (t >= 10.0 && t < 40.0) ? 2.0 : 0.0;
      r[1] = (t >= 20.0 && t < 60.0) ? 2.0 : 0.0;
      r[2] = 4.0;
      return;
  }
}

struct Result {
  double rmse[6] = {};  // x, y, z, phi, theta, psi
  double j = 0.0;       // J_x + J_y + J_z + J_psi, or 1e3 + (T - t_f) / T when diverged
  bool diverged = false;
  double failure_time = 0.0;
};

constexpr int kStates = 38;  // 12 plant, 6 integrators, 20 prefilter

// d/dt of the 38 states at time t under the gains k (docs/model.md section 4's 12-gain vector); the
// six tracked errors e1 into `error`.
inline void right_hand_side(Scenario s, const double k[12], double t, const double* y, double* dy,
                            double* error) {
  // Table I.
  const double Ixx = 7.5e-3, Iyy = 7.5e-3, Izz = 1.3e-2, Jr = 6e-5, l = 0.23, b = 3.5e-5,
               d = 7.5e-7, m = 0.65, g = 9.81;
  const double tilt_limit = std::numbers::pi / 4, pole = 10.0;
  // Section 3: five lags per channel; the filtered reference and its derivative.
  double raw[4], ref[4], ref_rate[4];
  raw_reference(s, t, raw);
  for (int c = 0; c < 4; ++c) {
    const double* q = y + 18 + 5 * c;
    double* dq = dy + 18 + 5 * c;
    dq[0] = pole * (raw[c] - q[0]);
    for (int i = 1; i < 5; ++i) dq[i] = pole * (q[i - 1] - q[i]);
    ref[c] = q[4];
    ref_rate[c] = pole * (q[3] - q[4]);
  }
  const double x = y[0], yy = y[1], z = y[2], vx = y[3], vy = y[4], vz = y[5];
  const double phi = y[6], theta = y[7], psi = y[8], p = y[9], q = y[10], r = y[11];
  const double* integral = y + 12;
  // Section 4.
  const double ex = ref[0] - x, ey = ref[1] - yy, ez = ref[2] - z;
  const double ux = k[0] * ex + k[1] * integral[0] + k[2] * (ref_rate[0] - vx);
  const double uy = k[0] * ey + k[1] * integral[1] + k[2] * (ref_rate[1] - vy);
  const double uz = k[3] * ez + k[4] * integral[2] + k[5] * (ref_rate[2] - vz);
  const double u1 = m * (g + uz) / (std::cos(phi) * std::cos(theta));
  const double phi_d = std::fmin(
      std::fmax(m / u1 * (ux * std::sin(psi) - uy * std::cos(psi)), -tilt_limit), tilt_limit);
  const double theta_d = std::fmin(
      std::fmax(m / u1 * (ux * std::cos(psi) + uy * std::sin(psi)), -tilt_limit), tilt_limit);
  const double ephi = phi_d - phi, etheta = theta_d - theta, epsi = ref[3] - psi;
  const double u2 = k[6] * ephi + k[7] * integral[3] - k[8] * p;
  const double u3 = k[6] * etheta + k[7] * integral[4] - k[8] * q;
  const double u4 = k[9] * epsi + k[10] * integral[5] + k[11] * (ref_rate[3] - r);
  // Section 2: the mixer inverted, Wr of eq. (4).
  const double odd = (u1 / b + u4 / d) / 2, even = (u1 / b - u4 / d) / 2;
  const double w1 = std::sqrt(std::fmax((odd - u2 / b) / 2, 0.0));
  const double w2 = std::sqrt(std::fmax((even - u3 / b) / 2, 0.0));
  const double w3 = std::sqrt(std::fmax((odd + u2 / b) / 2, 0.0));
  const double w4 = std::sqrt(std::fmax((even + u3 / b) / 2, 0.0));
  const double wr = w1 - w2 + w3 - w4;
  // Eq. (1).
  dy[0] = vx;
  dy[1] = vy;
  dy[2] = vz;
  dy[3] =
      (std::cos(psi) * std::sin(theta) * std::cos(phi) + std::sin(psi) * std::sin(phi)) * u1 / m;
  dy[4] =
      (std::sin(psi) * std::sin(theta) * std::cos(phi) - std::cos(psi) * std::sin(phi)) * u1 / m;
  dy[5] = std::cos(theta) * std::cos(phi) * u1 / m - g;
  dy[6] = p;
  dy[7] = q;
  dy[8] = r;
  dy[9] = ((Iyy - Izz) * q * r - Jr * wr * q + l * u2) / Ixx;
  dy[10] = ((Izz - Ixx) * p * r + Jr * wr * p + l * u3) / Iyy;
  dy[11] = ((Ixx - Iyy) * p * q + u4) / Izz;
  const double e[6] = {ex, ey, ez, ephi, etheta, epsi};
  for (int i = 0; i < 6; ++i) {
    dy[12 + i] = e[i];
    error[i] = e[i];
  }
}

// One flight from rest (docs/model.md sections 5 and 7) at step dt.
inline Result fly(Scenario s, const double k[12], double dt = 1e-3) {
  const double T = duration(s);
  const long K = std::lround(T / dt);
  std::array<double, kStates> y{}, k1, k2, k3, k4, stage;
  double error[6], sum[6] = {};
  long samples = 0;
  Result result;
  for (long n = 0; n < K; ++n) {
    const double t = static_cast<double>(n) * dt, t_half = (static_cast<double>(n) + 0.5) * dt,
                 t_next = static_cast<double>(n + 1) * dt;
    right_hand_side(s, k, t, y.data(), k1.data(), error);
    for (int i = 0; i < kStates; ++i) stage[i] = y[i] + dt / 2 * k1[i];
    right_hand_side(s, k, t_half, stage.data(), k2.data(), error);
    for (int i = 0; i < kStates; ++i) stage[i] = y[i] + dt / 2 * k2[i];
    right_hand_side(s, k, t_half, stage.data(), k3.data(), error);
    for (int i = 0; i < kStates; ++i) stage[i] = y[i] + dt * k3[i];
    right_hand_side(s, k, t_next, stage.data(), k4.data(), error);
    for (int i = 0; i < kStates; ++i) y[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    bool finite = true;
    for (double v : y) finite = finite && std::isfinite(v);
    if (!finite || std::abs(y[6]) > 1.5 || std::abs(y[7]) > 1.5) {
      result.diverged = true;
      result.failure_time = t_next;
      break;
    }
    // The sample at t_{n+1}: the fifth right-hand side, at the state just reached.
    right_hand_side(s, k, t_next, y.data(), stage.data(), error);
    for (int i = 0; i < 6; ++i) sum[i] += error[i] * error[i];
    ++samples;
  }
  for (int i = 0; i < 6 && samples > 0; ++i)
    result.rmse[i] = std::sqrt(sum[i] / static_cast<double>(samples));
  result.j = result.diverged ? 1e3 + (T - result.failure_time) / T
                             : result.rmse[0] + result.rmse[1] + result.rmse[2] + result.rmse[5];
  return result;
}

}  // namespace quadtune::plain
