// quadtune-plain-flight: one flight of the plain reference loop (benchmarks/plain_loop.h) at the
// paper's gains, as a whole process, to set against `quadtune simulate --scenario S`:
//
//   hyperfine -N './build/quadtune-plain-flight square' './build/quadtune simulate --scenario
//   square'
//
// Prints the flight's J in the format of `quadtune simulate`.

#include <cstdio>

#include "benchmarks/plain_loop.h"

int main(int argc, char** argv) {
  const char* name = argc > 1 ? argv[1] : "square";
  quadtune::plain::Scenario scenario = quadtune::plain::Scenario::kSquare;
  if (argc > 2 || !quadtune::plain::scenario_named(name, scenario)) {
    std::fprintf(stderr, "usage: quadtune-plain-flight [step|figure8|helix|square]\n");
    return 2;
  }
  const double paper[12] = {22.14, 1.27, 10.82, 24.53, 1.01, 12.49, 7, 0.2, 2.16, 5.06, 6.07, 0.8};
  const quadtune::plain::Result r = quadtune::plain::fly(scenario, paper);
  if (r.diverged)
    std::printf("%-8s diverged at t = %.3f s: J = %.6g\n", name, r.failure_time, r.j);
  else
    std::printf("%-8s J = %.6g  (J_x %.6g, J_y %.6g, J_z %.6g, J_psi %.6g)\n", name, r.j, r.rmse[0],
                r.rmse[1], r.rmse[2], r.rmse[5]);
  return 0;
}
