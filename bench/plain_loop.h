#pragma once

// The plain loop that the speed targets are measured against (MODEL.md section 8's cost line,
// DESIGN.md section 8, issue 13): one `step` flight as a plain scalar C++ loop of the literal
// 38-state ODE of MODEL.md section 5 (plant 12, integrators 6, prefilter 20) with classical RK4,
// written out without the library's templates, its shared reference table or its tricks. Each
// step costs five right-hand sides: k1..k4, and one more at the state reached for the fitness
// sample (which reads the phi_d and theta_d the controller computes there). C library sin and cos.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace quadtune::plain_loop {

using State = std::array<double, 38>;

// The paper's constants (MODEL.md section 1) and the `step` scenario (section 6).
struct Model {
  double Ixx = 7.5e-3, Iyy = 7.5e-3, Izz = 1.3e-2, Jr = 6e-5, l = 0.23, b = 3.5e-5, d = 7.5e-7,
         m = 0.65, g = 9.81;
  double target[4] = {1.0, 1.0, 1.0, std::numbers::pi / 6};  // x_d, y_d, z_d, psi_d
  double tilt_limit = std::numbers::pi / 4;
};

// d/dt of the 38 states with the 12 shared gains k of MODEL.md section 4; `error` gets the six
// tracked errors (x, y, z, phi, theta, psi).
inline void rhs(const Model& p, const double* k, const State& s, State& ds, double* error) {
  const double x = s[0], y = s[1], z = s[2], vx = s[3], vy = s[4], vz = s[5];
  const double phi = s[6], theta = s[7], psi = s[8], dphi = s[9], dtheta = s[10], dpsi = s[11];
  const double* integral = &s[12];
  const double* q = &s[18];  // 4 channels x 5 lags
  double ref[4], ref_rate[4];
  for (int c = 0; c < 4; ++c) {
    const double* qc = q + 5 * c;
    double previous = p.target[c];
    for (int i = 0; i < 5; ++i) {
      ds[18 + 5 * c + i] = 10.0 * (previous - qc[i]);
      previous = qc[i];
    }
    ref[c] = qc[4];
    ref_rate[c] = 10.0 * (qc[3] - qc[4]);
  }
  const double ex = ref[0] - x, ey = ref[1] - y, ez = ref[2] - z;
  const double ux = k[0] * ex + k[1] * integral[0] + k[2] * (ref_rate[0] - vx);
  const double uy = k[0] * ey + k[1] * integral[1] + k[2] * (ref_rate[1] - vy);
  const double uz = k[3] * ez + k[4] * integral[2] + k[5] * (ref_rate[2] - vz);
  const double u1 = p.m * (p.g + uz) / (std::cos(phi) * std::cos(theta));
  const double phi_d =
      std::clamp(p.m / u1 * (ux * std::sin(psi) - uy * std::cos(psi)), -p.tilt_limit, p.tilt_limit);
  const double theta_d =
      std::clamp(p.m / u1 * (ux * std::cos(psi) + uy * std::sin(psi)), -p.tilt_limit, p.tilt_limit);
  const double ephi = phi_d - phi, etheta = theta_d - theta, epsi = ref[3] - psi;
  const double u2 = k[6] * ephi + k[7] * integral[3] - k[8] * dphi;
  const double u3 = k[6] * etheta + k[7] * integral[4] - k[8] * dtheta;
  const double u4 = k[9] * epsi + k[10] * integral[5] + k[11] * (ref_rate[3] - dpsi);
  // The inverse mixer (eq. 3) for the rotor speeds, which only feed Wr (eq. 4).
  const double a = u1 / p.b, bb = u4 / p.d;
  const double w1 = 0.25 * (a + bb) - 0.5 * u2 / p.b, w3 = 0.25 * (a + bb) + 0.5 * u2 / p.b;
  const double w2 = 0.25 * (a - bb) - 0.5 * u3 / p.b, w4 = 0.25 * (a - bb) + 0.5 * u3 / p.b;
  const double wr = std::sqrt(std::fmax(w1, 0.0)) - std::sqrt(std::fmax(w2, 0.0)) +
                    std::sqrt(std::fmax(w3, 0.0)) - std::sqrt(std::fmax(w4, 0.0));
  ds[0] = vx;
  ds[1] = vy;
  ds[2] = vz;
  ds[3] =
      (std::cos(psi) * std::sin(theta) * std::cos(phi) + std::sin(psi) * std::sin(phi)) * u1 / p.m;
  ds[4] =
      (std::sin(psi) * std::sin(theta) * std::cos(phi) - std::cos(psi) * std::sin(phi)) * u1 / p.m;
  ds[5] = std::cos(theta) * std::cos(phi) * u1 / p.m - p.g;
  ds[6] = dphi;
  ds[7] = dtheta;
  ds[8] = dpsi;
  ds[9] = ((p.Iyy - p.Izz) * dtheta * dpsi - p.Jr * wr * dtheta + p.l * u2) / p.Ixx;
  ds[10] = ((p.Izz - p.Ixx) * dphi * dpsi + p.Jr * wr * dphi + p.l * u3) / p.Iyy;
  ds[11] = ((p.Ixx - p.Iyy) * dphi * dtheta + u4) / p.Izz;
  const double errors[6] = {ex, ey, ez, ephi, etheta, epsi};
  for (int i = 0; i < 6; ++i) ds[12 + i] = errors[i];
  if (error)
    for (int i = 0; i < 6; ++i) error[i] = errors[i];
}

// J = J_x + J_y + J_z + J_psi of one `step` flight (10 s at dt = 1 ms) under the 12 gains k;
// a diverged run scores 1e3 + (T - t_f) / T (MODEL.md section 7).
inline double step_fitness(const double* k) {
  const Model p;
  const double dt = 1e-3, duration = 10.0;
  const long steps = 10000;
  State y{}, k1, k2, k3, k4, stage;
  double sum[6] = {};
  for (long n = 0; n < steps; ++n) {
    rhs(p, k, y, k1, nullptr);
    for (int i = 0; i < 38; ++i) stage[i] = y[i] + 0.5 * dt * k1[i];
    rhs(p, k, stage, k2, nullptr);
    for (int i = 0; i < 38; ++i) stage[i] = y[i] + 0.5 * dt * k2[i];
    rhs(p, k, stage, k3, nullptr);
    for (int i = 0; i < 38; ++i) stage[i] = y[i] + dt * k3[i];
    rhs(p, k, stage, k4, nullptr);
    for (int i = 0; i < 38; ++i) y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    bool diverged = std::abs(y[6]) > 1.5 || std::abs(y[7]) > 1.5;
    for (double v : y) diverged = diverged || !std::isfinite(v);
    if (diverged) return 1e3 + (duration - static_cast<double>(n + 1) * dt) / duration;
    double error[6];
    rhs(p, k, y, stage, error);  // the sample at t_{n+1}
    for (int i = 0; i < 6; ++i) sum[i] += error[i] * error[i];
  }
  double j = 0.0;
  for (int i : {0, 1, 2, 5}) j += std::sqrt(sum[i] / static_cast<double>(steps));
  return j;
}

}  // namespace quadtune::plain_loop
