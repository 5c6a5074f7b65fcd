#pragma once

// Dryden turbulence (docs/model.md section 9.4, MIL-F-8785C low altitude): the forming filters
// driven by unit white noise, in their exact discretisation at step T (docs/model.md section 9.4),
// starting from their stationary distribution, so that each component's standard deviation is
// sigma at every step:
//   H_u(s) = sigma sqrt(2 tau) / (1 + tau s)
//   H_v(s) = H_w(s) = sigma sqrt(tau) (1 + sqrt(3) tau s) / (1 + tau s)^2
// A generator `normal()` supplies the N(0, 1) draws.

#include <cmath>

namespace quadtune {

// The first-order (u) filter: u_{k+1} = e^{-T/tau} u_k + sigma sqrt(1 - e^{-2T/tau}) n.
class DrydenFirstOrder {
 public:
  DrydenFirstOrder(double sigma, double tau, double dt)
      : sigma_(sigma),
        decay_(std::exp(-dt / tau)),
        drive_(sigma * std::sqrt(-std::expm1(-2.0 * dt / tau))) {}

  template <class Normal>
  void start(Normal& normal) {
    u_ = sigma_ * normal();
  }
  template <class Normal>
  void step(Normal& normal) {
    u_ = decay_ * u_ + drive_ * normal();
  }
  double value() const { return u_; }

 private:
  double sigma_, decay_, drive_;
  double u_ = 0.0;
};

// The second-order (v, w) filter as the states x1' = x2, x2' = -a^2 x1 - 2a x2 + w(t), a = 1/tau,
// output sigma sqrt(tau) (a^2 x1 + sqrt(3) a x2); the step is x_{k+1} = Phi x_k + chol(Qd) n.
class DrydenSecondOrder {
 public:
  DrydenSecondOrder(double sigma, double tau, double dt) : a_(1.0 / tau) {
    const double a = a_, e = std::exp(-a * dt);
    phi11_ = e * (1.0 + a * dt);
    phi12_ = e * dt;
    phi21_ = -e * a * a * dt;
    phi22_ = e * (1.0 - a * dt);
    // Qd = int_0^T e^{As} B B^T e^{A's} ds with I_n = int_0^T s^n e^{-2as} ds.
    const double i0 = moment(0, 2.0 * a, dt), i1 = moment(1, 2.0 * a, dt),
                 i2 = moment(2, 2.0 * a, dt);
    const double q11 = i2, q12 = i1 - a * i2, q22 = i0 - 2.0 * a * i1 + a * a * i2;
    l11_ = std::sqrt(q11);
    l21_ = q12 / l11_;
    l22_ = std::sqrt(q22 - l21_ * l21_);
    out1_ = sigma * std::sqrt(tau) * a * a;
    out2_ = sigma * std::sqrt(tau) * std::sqrt(3.0) * a;
  }

  // Stationary: x1 ~ N(0, 1/(4 a^3)), x2 ~ N(0, 1/(4 a)), uncorrelated.
  template <class Normal>
  void start(Normal& normal) {
    x1_ = normal() / std::sqrt(4.0 * a_ * a_ * a_);
    x2_ = normal() / std::sqrt(4.0 * a_);
  }
  template <class Normal>
  void step(Normal& normal) {
    const double n1 = normal(), n2 = normal();
    const double x1 = phi11_ * x1_ + phi12_ * x2_ + l11_ * n1;
    const double x2 = phi21_ * x1_ + phi22_ * x2_ + l21_ * n1 + l22_ * n2;
    x1_ = x1;
    x2_ = x2;
  }
  double value() const { return out1_ * x1_ + out2_ * x2_; }

  // int_0^T s^n e^{-k s} ds. By its series where kT < 1: the closed forms cancel there (at
  // T/tau = 4e-5 the leading terms of I_2 agree to 13 digits).
  static double moment(int n, double k, double T) {
    const double kt = k * T;
    if (kt < 1.0) {
      double sum = 0.0, term = std::pow(T, n + 1);  // (-k)^j T^{n+j+1} / j!
      for (int j = 0; j < 40; ++j) {
        sum += term / (n + j + 1);
        term *= -kt / (j + 1);
      }
      return sum;
    }
    const double e = std::exp(-kt);
    switch (n) {
      case 0:
        return (1.0 - e) / k;
      case 1:
        return (1.0 - e * (1.0 + kt)) / (k * k);
      default:
        return (2.0 - e * (2.0 + 2.0 * kt + kt * kt)) / (k * k * k);
    }
  }

 private:
  double a_;
  double phi11_, phi12_, phi21_, phi22_;
  double l11_, l21_, l22_;
  double out1_, out2_;
  double x1_ = 0.0, x2_ = 0.0;
};

}  // namespace quadtune
