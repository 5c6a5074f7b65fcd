#pragma once

// `pso`: particle swarm optimization with the constriction coefficients of M. Clerc and
// J. Kennedy, "The particle swarm - explosion, stability, and convergence in a multidimensional
// complex space", IEEE Trans. Evolutionary Computation 6(1):58-73, 2002.
//
// The update is written in its equivalent inertia form,
//
//   v <- w v + c1 r1 (p - x) + c2 r2 (g - x),   x <- x + v,
//
// with w = chi = 0.7298 and c1 = c2 = chi * 2.05 = 1.49618, which is Clerc and Kennedy's
// constricted update chi (v + 2.05 r1 (p - x) + 2.05 r2 (g - x)) exactly. p is the particle's
// personal best, g the best personal best of its neighbourhood: the whole swarm ("global"), or
// the particle and its two neighbours on a ring of particle indices ("ring", the lbest topology
// with k = 2). r1 and r2 are drawn uniformly in [0, 1) afresh for every component.
//
// Each component of v is clamped to [-vmax_j, vmax_j], vmax_j = velocity_clamp * (upper_j -
// lower_j) (Eberhart and Shi's velocity clamp, half the box width by default).
//
// Initial state: positions uniform in the box; velocities v_j = (u_j - x_j) / 2 with u uniform
// in the box (the half-difference start of SPSO 2006), so x + v stays inside the box.
//
// Bounds: a particle that leaves the box is clamped to it and the offending velocity component
// is zeroed ("absorbing walls", see move_within_box in optimizers/population.h). Every evaluated
// point therefore lies inside the box.
//
// Each iteration moves the whole swarm synchronously and evaluates it as one batch, then updates
// the personal bests. It runs until the budget is spent or an observer stops it.

#include <cstddef>
#include <span>
#include <string>

#include "quadtune/optimizers/optimizer.h"
#include "quadtune/optimizers/random.h"

namespace quadtune {

struct PsoOptions {
  std::size_t population = 30;
  double inertia = 0.7298;  // w, Clerc and Kennedy's constriction coefficient chi
  double c1 = 1.49618;      // cognitive coefficient, chi * 2.05
  double c2 = 1.49618;      // social coefficient, chi * 2.05
  std::string topology = "global";
  double velocity_clamp = 0.5;  // vmax as a fraction of the box width

  template <class Visitor>
  void visit(Visitor& v) {
    v("population", population, "number of particles");
    v("inertia", inertia, "inertia weight w (the constriction coefficient chi), in [0, 1)");
    v("c1", c1, "cognitive coefficient: attraction to the particle's own best");
    v("c2", c2, "social coefficient: attraction to the neighbourhood's best");
    v("topology", topology, "neighbourhood: global (whole swarm) or ring (self and 2 neighbours)");
    v("velocity_clamp", velocity_clamp,
      "largest velocity per coordinate, as a fraction of the box");
  }
  std::string validate() const;
};

// One particle's velocity update, in place:
//   v_j <- clamp(w v_j + c1 r1 (p_j - x_j) + c2 r2 (g_j - x_j), -vmax_j, vmax_j)
// with r1, r2 uniform in [0, 1) drawn per component (r1 then r2) from `random`.
void pso_update_velocity(std::span<double> velocity, std::span<const double> position,
                         std::span<const double> personal_best,
                         std::span<const double> neighbourhood_best,
                         std::span<const double> max_velocity, const PsoOptions& options,
                         Random& random);

class ParticleSwarm {
 public:
  static constexpr const char* kName = "pso";
  static constexpr const char* kDescription =
      "particle swarm with constriction, global or ring topology (Clerc & Kennedy 2002)";
  using Options = PsoOptions;

  explicit ParticleSwarm(const Options& options) : options_(options) {}
  const Options& options() const { return options_; }
  Outcome run(Context& context) const;

 private:
  Options options_;
};

}  // namespace quadtune
