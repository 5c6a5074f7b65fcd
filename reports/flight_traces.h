#pragma once

// What the report needs from the plant, declared here so that reports/ never includes a plant or
// benchmark header (docs/design.md section 2): cli/report_flights.h implements it with the
// simulation the tuning problems use.

#include <span>
#include <string>
#include <vector>

namespace quadtune::reports {

// One closed-loop flight as time series, one entry per simulation sample from t = 0.
struct FlightTrace {
  std::string scenario;
  std::vector<double> t;
  std::vector<double> u1, u2, u3, u4;           // the inputs acting on the body
  std::vector<double> phi, theta, psi;          // attitude, rad
  std::vector<double> phi_c, theta_c, psi_ref;  // attitude commands and the prefiltered yaw
  std::vector<double> x, y, z;                  // position, m
  std::vector<double> x_ref, y_ref, z_ref;      // prefiltered references, m
  double j = 0.0;         // J = J_x + J_y + J_z + J_psi, the penalty when diverged
  bool diverged = false;  // docs/model.md section 5
  double failure_time = 0.0;
};

class FlightSimulator {
 public:
  virtual ~FlightSimulator() = default;
  // The full gain vector of `problem`'s layout (a record's best_gains) flown on `scenario`.
  // Throws std::invalid_argument for an unknown problem or scenario or a wrong gain count.
  virtual FlightTrace fly(const std::string& problem, std::span<const double> best_gains,
                          const std::string& scenario) const = 0;
  // The paper's gains (docs/model.md section 8) flown on `scenario`.
  virtual FlightTrace fly_paper_gains(const std::string& scenario) const = 0;
};

}  // namespace quadtune::reports
