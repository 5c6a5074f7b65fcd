#include "quadtune/optimizers/cmaes_state.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "quadtune/optimizers/symmetric_eigen.h"

namespace quadtune {

CmaesParameters cmaes_parameters(std::size_t n, std::size_t lambda, bool diagonal) {
  CmaesParameters p;
  const double dim = static_cast<double>(n);
  p.n = n;
  p.lambda = lambda;
  p.mu = lambda / 2;
  // Eq. (49): w'_i = ln((lambda + 1) / 2) - ln i.
  std::vector<double> prime(lambda);
  for (std::size_t i = 0; i < lambda; ++i)
    prime[i] = std::log((static_cast<double>(lambda) + 1.0) / 2.0) - std::log(i + 1.0);
  double positive = 0.0, positive_squares = 0.0, negative = 0.0, negative_squares = 0.0;
  for (std::size_t i = 0; i < lambda; ++i) {
    double& sum = i < p.mu ? positive : negative;
    double& squares = i < p.mu ? positive_squares : negative_squares;
    sum += prime[i];
    squares += prime[i] * prime[i];
  }
  p.mueff = positive * positive / positive_squares;
  const double mueff_minus = negative_squares > 0.0 ? negative * negative / negative_squares : 0.0;

  // Eq. (55)-(58), alpha_cov = 2.
  constexpr double kAlphaCov = 2.0;
  p.c1 = kAlphaCov / ((dim + 1.3) * (dim + 1.3) + p.mueff);
  p.cmu = std::min(1.0 - p.c1, kAlphaCov * (p.mueff - 2.0 + 1.0 / p.mueff) /
                                   ((dim + 2.0) * (dim + 2.0) + kAlphaCov * p.mueff / 2.0));
  if (diagonal) {
    const double faster = (dim + 2.0) / 3.0;
    p.c1 = std::min(1.0, p.c1 * faster);
    p.cmu = std::min(1.0 - p.c1, p.cmu * faster);
  }

  // Eq. (50)-(53): the negative weights sum to -min(alpha_mu, alpha_mueff, alpha_posdef).
  double negative_scale = 1.0 + 2.0 * mueff_minus / (p.mueff + 2.0);  // alpha_mueff^-
  if (p.cmu > 0.0)
    negative_scale =
        std::min({negative_scale, 1.0 + p.c1 / p.cmu, (1.0 - p.c1 - p.cmu) / (dim * p.cmu)});
  p.weights.resize(lambda);
  for (std::size_t i = 0; i < lambda; ++i)
    p.weights[i] = i < p.mu         ? prime[i] / positive
                   : negative < 0.0 ? negative_scale * prime[i] / -negative
                                    : 0.0;

  // Eq. (54) and (55): the cumulation constants and the damping.
  p.cs = (p.mueff + 2.0) / (dim + p.mueff + 5.0);
  p.damps = 1.0 + 2.0 * std::max(0.0, std::sqrt((p.mueff - 1.0) / (dim + 1.0)) - 1.0) + p.cs;
  p.cc = (4.0 + p.mueff / dim) / (dim + 4.0 + 2.0 * p.mueff / dim);
  p.chi_n = std::sqrt(dim) * (1.0 - 1.0 / (4.0 * dim) + 1.0 / (21.0 * dim * dim));
  p.eigen_interval = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::floor(1.0 / ((p.c1 + p.cmu) * dim * 10.0))));
  return p;
}

CmaesState::CmaesState(const CmaesParameters& parameters, std::vector<double> mean, double sigma,
                       bool diagonal)
    : p_(parameters),
      diagonal_(diagonal),
      mean_(std::move(mean)),
      previous_mean_(mean_),
      sigma_(sigma),
      pc_(p_.n, 0.0),
      ps_(p_.n, 0.0),
      d_(p_.n, 1.0),
      eigenvalues_(p_.n, 1.0) {
  const std::size_t n = p_.n;
  if (diagonal_) {
    c_.assign(n, 1.0);
  } else {
    c_.assign(n * n, 0.0);
    b_.assign(n * n, 0.0);
    for (std::size_t i = 0; i < n; ++i) c_[i * n + i] = b_[i * n + i] = 1.0;
  }
}

void CmaesState::transform(std::span<const double> z, std::span<double> y) const {
  const std::size_t n = p_.n;
  for (std::size_t i = 0; i < n; ++i) {
    if (diagonal_) {
      y[i] = d_[i] * z[i];
      continue;
    }
    double sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) sum += b_[i * n + k] * d_[k] * z[k];
    y[i] = sum;
  }
}

void CmaesState::inverse_sqrt(std::span<const double> y, std::span<double> out) const {
  const std::size_t n = p_.n;
  if (diagonal_) {
    for (std::size_t i = 0; i < n; ++i) out[i] = y[i] / d_[i];
    return;
  }
  std::vector<double> t(n, 0.0);  // D^-1 B^T y
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < n; ++i) t[k] += b_[i * n + k] * y[i];
    t[k] /= d_[k];
  }
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) sum += b_[i * n + k] * t[k];
    out[i] = sum;
  }
}

void CmaesState::sample(Random& random, std::span<double> points) const {
  const std::size_t n = p_.n;
  std::vector<double> z(n), y(n);
  for (std::size_t k = 0; k * n < points.size(); ++k) {
    for (double& v : z) v = random.normal();
    transform(z, y);
    for (std::size_t i = 0; i < n; ++i) points[k * n + i] = mean_[i] + sigma_ * y[i];
  }
}

void CmaesState::update(std::span<const double> points, std::span<const double> fitness) {
  const std::size_t n = p_.n, lambda = p_.lambda;
  std::vector<std::size_t> order(lambda);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return fitness[a] < fitness[b]; });
  // y_k = (x_k:lambda - m) / sigma, by rank.
  std::vector<double> y(lambda * n);
  for (std::size_t k = 0; k < lambda; ++k)
    for (std::size_t i = 0; i < n; ++i)
      y[k * n + i] = (points[order[k] * n + i] - mean_[i]) / sigma_;
  auto row = [&](std::size_t k) { return std::span<const double>(y).subspan(k * n, n); };

  // Eq. (41): the mean moves by the weighted mean step of the mu best.
  std::vector<double> step(n, 0.0);
  for (std::size_t k = 0; k < p_.mu; ++k)
    for (std::size_t i = 0; i < n; ++i) step[i] += p_.weights[k] * y[k * n + i];
  previous_mean_ = mean_;
  for (std::size_t i = 0; i < n; ++i) mean_[i] += sigma_ * step[i];
  ++generation_;

  // Eq. (43): the conjugate evolution path, and the stall indicator h_sigma (after eq. 45).
  std::vector<double> whitened(n);
  inverse_sqrt(step, whitened);
  const double ps_rate = std::sqrt(p_.cs * (2.0 - p_.cs) * p_.mueff);
  double ps_norm2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    ps_[i] = (1.0 - p_.cs) * ps_[i] + ps_rate * whitened[i];
    ps_norm2 += ps_[i] * ps_[i];
  }
  const double ps_norm = std::sqrt(ps_norm2);
  const double unbias =
      std::sqrt(1.0 - std::pow(1.0 - p_.cs, 2.0 * static_cast<double>(generation_)));
  const bool hsig = ps_norm / unbias < (1.4 + 2.0 / (static_cast<double>(n) + 1.0)) * p_.chi_n;

  // Eq. (45): the evolution path.
  const double pc_rate = hsig ? std::sqrt(p_.cc * (2.0 - p_.cc) * p_.mueff) : 0.0;
  for (std::size_t i = 0; i < n; ++i) pc_[i] = (1.0 - p_.cc) * pc_[i] + pc_rate * step[i];

  // Eq. (46)-(47): the negative weights act on steps rescaled to length sqrt(n) in the metric
  // of C, which keeps C positive definite.
  std::vector<double> w = p_.weights;
  for (std::size_t k = 0; k < lambda; ++k) {
    if (w[k] >= 0.0) continue;
    inverse_sqrt(row(k), whitened);
    double norm2 = 0.0;
    for (double v : whitened) norm2 += v * v;
    w[k] = norm2 > 0.0 ? w[k] * static_cast<double>(n) / norm2 : 0.0;
  }
  const double weight_sum = std::accumulate(p_.weights.begin(), p_.weights.end(), 0.0);
  const double delta_h = hsig ? 0.0 : p_.cc * (2.0 - p_.cc);
  const double decay = 1.0 + p_.c1 * delta_h - p_.c1 - p_.cmu * weight_sum;
  auto entry = [&](std::size_t i, std::size_t j, double old) {
    double rank_mu = 0.0;
    for (std::size_t k = 0; k < lambda; ++k) rank_mu += w[k] * y[k * n + i] * y[k * n + j];
    return decay * old + p_.c1 * pc_[i] * pc_[j] + p_.cmu * rank_mu;
  };
  if (diagonal_) {
    for (std::size_t i = 0; i < n; ++i) c_[i] = entry(i, i, c_[i]);
  } else {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i; j < n; ++j)
        c_[i * n + j] = c_[j * n + i] = entry(i, j, c_[i * n + j]);
  }

  // Eq. (44): CSA.
  sigma_ *= std::exp((p_.cs / p_.damps) * (ps_norm / p_.chi_n - 1.0));

  if (diagonal_ || generation_ - decomposed_at_ >= p_.eigen_interval) decompose();
}

void CmaesState::decompose() {
  const std::size_t n = p_.n;
  decomposed_at_ = generation_;
  if (diagonal_)
    eigenvalues_ = c_;
  else
    symmetric_eigen(c_, n, eigenvalues_, b_);
  // A non-positive eigenvalue (rounding) ends the run by the condition test before it is used.
  for (std::size_t k = 0; k < n; ++k) d_[k] = std::sqrt(std::max(eigenvalues_[k], 0.0));
}

}  // namespace quadtune
