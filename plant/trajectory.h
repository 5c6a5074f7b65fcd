#pragma once

// Reference trajectories (docs/model.md section 6): the raw, unfiltered x_d, y_d, z_d and psi_d.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace quadtune {

struct RawReference {
  double x = 0, y = 0, z = 0, psi = 0;
};

class Trajectory {
 public:
  using Function = std::function<RawReference(double t)>;

  Trajectory(std::string name, double duration, Function reference)
      : name_(std::move(name)), duration_(duration), reference_(std::move(reference)) {}

  const std::string& name() const { return name_; }
  double duration() const { return duration_; }  // T, s
  RawReference at(double t) const { return reference_(t); }

  // A reference that holds x_d, y_d, z_d, psi_d from t = 0 for `duration` seconds.
  static Trajectory constant(std::string name, RawReference hold, double duration);

 private:
  std::string name_;
  double duration_;
  Function reference_;
};

// The built-in scenarios, in the order `quadtune list` prints them.
const std::vector<std::string>& scenario_names();

// One line that says what a scenario is, for `quadtune list`.
std::string scenario_description(std::string_view name);

// The scenario of that name; throws std::invalid_argument, naming the valid ones, if unknown.
Trajectory make_scenario(std::string_view name);

}  // namespace quadtune
