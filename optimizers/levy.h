#pragma once

// Lévy-stable steps by Mantegna's algorithm (R. N. Mantegna, "Fast, accurate algorithm for
// numerical simulation of Lévy stable stochastic processes", Phys. Rev. E 49, 4677, 1994), as
// X.-S. Yang's flower pollination and cuckoo search codes draw them:
//
//   s = u / |v|^(1/lambda),   u ~ N(0, sigma_u^2),   v ~ N(0, 1),
//   sigma_u = [ Gamma(1 + lambda) sin(pi lambda / 2)
//               / (Gamma((1 + lambda) / 2) lambda 2^((lambda - 1) / 2)) ]^(1/lambda),
//
// with sigma_u = 0.696575... for lambda = 1.5. The tail is P(|s| > x) ~ C x^(-lambda), the tail
// of a symmetric Lévy-stable law of index lambda; the body is not exactly that law (Mantegna's
// extra nonlinear transform, which fixes the body, is not applied here, nor in Yang's codes).
//
// The seed paper (Glida, Abdou, Chelihi, FPA-tuned PID for a quadrotor, eq. 21-23) misprints
// these formulas: eq. 23 calls the bracket raised to 1/lambda a variance, "sigma^2", where it is
// the standard deviation sigma_u, and puts "sigma^2 =" inside that bracket; eq. 22 writes
// "N ~ (0, 1)" for v ~ N(0, 1); and eq. 19, the Lévy density's tail, has sin(pi/2) for
// sin(pi lambda / 2). The formulas above are Mantegna's, which are what the paper cites.
//
// Valid for 0 < lambda < 2: at lambda = 2 the sine vanishes, sigma_u = 0 and every step is 0.

#include "quadtune/optimizers/random.h"

namespace quadtune {

// True when Mantegna's algorithm is defined for this index: 0 < lambda < 2.
bool is_valid_levy_index(double lambda);

// sigma_u above; lambda in (0, 2).
double mantegna_sigma(double lambda);

// One step s; sigma should be mantegna_sigma(lambda), computed once per run. Draws u, then v
// (v again in the probability-2^-53 event that it is exactly 0, so that s is always finite).
double levy_step(Random& random, double lambda, double sigma);

}  // namespace quadtune
