#pragma once

// One run of the (mu/mu_w, lambda)-CMA-ES as N. Hansen, "The CMA Evolution Strategy: A Tutorial",
// arXiv:1604.00772, 2016, gives it: the default parameters of its Table 1 (recombination weights,
// negative ones included, and the learning rates), sampling by eq. (38)-(40), the mean by (41),
// cumulative step-size adaptation (CSA) by (43)-(44), the rank-one and rank-mu covariance update
// with the negative weights rescaled by (46)-(47), and the eigen-decomposition of C done lazily,
// every 1 / ((c1 + c_mu) n 10) generations (appendix B.2). c_m = 1.
//
// With `diagonal`, C is kept diagonal: sep-CMA-ES (R. Ros and N. Hansen, "A Simple Modification in
// CMA-ES Achieving Linear Time and Space Complexity", PPSN X, LNCS 5199:296-305, 2008), whose
// covariance learning rates are (n + 2) / 3 times the full ones. It learns scalings, not
// rotations.
//
// The state knows nothing of the box: it works on whatever coordinates it is given (`cmaes`
// gives it the box scaled to [0, 1]^n).

#include <cstddef>
#include <span>
#include <vector>

#include "quadtune/optimizers/random.h"

namespace quadtune {

struct CmaesParameters {
  std::size_t n = 0;
  std::size_t lambda = 0;
  std::size_t mu = 0;              // floor(lambda / 2) positive weights
  std::vector<double> weights;     // lambda of them, by rank: positive, then zero or negative
  double mueff = 0.0;              // variance-effective selection mass of the positive weights
  double cc = 0.0, cs = 0.0;       // cumulation constants of p_c and p_sigma
  double c1 = 0.0, cmu = 0.0;      // rank-one and rank-mu learning rates
  double damps = 0.0;              // d_sigma
  double chi_n = 0.0;              // E||N(0, I)||
  std::size_t eigen_interval = 1;  // generations between eigen-decompositions
};

// Table 1 of the tutorial for dimension n and population lambda >= 2; with `diagonal`, c1 and
// c_mu scaled by (n + 2) / 3 (Ros & Hansen 2008) before the negative weights are bounded by them.
CmaesParameters cmaes_parameters(std::size_t n, std::size_t lambda, bool diagonal);

class CmaesState {
 public:
  CmaesState(const CmaesParameters& parameters, std::vector<double> mean, double sigma,
             bool diagonal);

  // Fills `points` (row-major, points.size() / n of them) with x_k = m + sigma B D z_k, z_k
  // standard normal, drawn in order from `random`.
  void sample(Random& random, std::span<double> points) const;
  // One generation's update from its lambda points and their fitness (lower is better).
  void update(std::span<const double> points, std::span<const double> fitness);

  const CmaesParameters& parameters() const { return p_; }
  std::size_t generation() const { return generation_; }  // updates done
  const std::vector<double>& mean() const { return mean_; }
  const std::vector<double>& previous_mean() const { return previous_mean_; }
  double sigma() const { return sigma_; }
  const std::vector<double>& evolution_path() const { return pc_; }
  // C's diagonal, its eigenvalues and eigenvectors (column k of the row-major n x n matrix; the
  // identity when diagonal), as of the last decomposition.
  double covariance(std::size_t i) const { return diagonal_ ? c_[i] : c_[i * p_.n + i]; }
  const std::vector<double>& eigenvalues() const { return eigenvalues_; }
  double eigenvector(std::size_t i, std::size_t k) const {
    return diagonal_ ? (i == k ? 1.0 : 0.0) : b_[i * p_.n + k];
  }

 private:
  void transform(std::span<const double> z, std::span<double> y) const;       // y = B D z
  void inverse_sqrt(std::span<const double> y, std::span<double> out) const;  // C^(-1/2) y
  void decompose();

  CmaesParameters p_;
  bool diagonal_;
  std::vector<double> mean_, previous_mean_;
  double sigma_;
  std::vector<double> pc_, ps_;
  std::vector<double> c_;  // n x n, or its diagonal
  std::vector<double> b_;  // eigenvectors (full only)
  std::vector<double> d_;  // sqrt of the eigenvalues
  std::vector<double> eigenvalues_;
  std::size_t generation_ = 0;
  std::size_t decomposed_at_ = 0;
};

}  // namespace quadtune
