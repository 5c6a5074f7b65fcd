// quadtune.simulate() and quadtune.held_out(): the flight of `quadtune simulate --json --csv`
// (problems/scenario_flight.h) and the held-out test of a result record (problems/held_out.h),
// from the same C++ code, so the numbers are the tool's.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <string>
#include <vector>

#include "bindings.h"
#include "conversions.h"
#include "quadtune/campaign/version.h"
#include "quadtune/controllers/gains.h"
#include "quadtune/optimizers/point_checks.h"
#include "quadtune/plant/trajectory.h"
#include "quadtune/problems/held_out.h"
#include "quadtune/problems/scenario_flight.h"

namespace quadtune::python {
namespace {

// 'paper', a comma-separated string as --gains takes, or 12 numbers (18 in step18's layout).
FlightGains gains_from(const py::handle& gains) {
  if (py::isinstance<py::str>(gains)) return parse_flight_gains(gains.cast<std::string>());
  const Float64Array array = float64_array(gains, 1, "gains");
  const std::span<const double> values(array.data(), static_cast<std::size_t>(array.size()));
  FlightGains out = flight_gains(values);
  if (const std::string error = points_error(values, values.size(), {}, {}, "gains", true);
      !error.empty())
    throw std::invalid_argument(error);
  return out;
}

py::dict simulate(const std::string& scenario, const py::handle& gains_value,
                  const py::handle& settings_value) {
  const ModelSettings settings = settings_from(settings_value);
  make_scenario(scenario);  // an unknown scenario is reported first, as by the tool
  const FlightGains gains = gains_from(gains_value);
  std::vector<std::array<double, kFlightColumnCount>> samples;
  nlohmann::ordered_json summary;
  {
    const py::gil_scoped_release release;
    summary = fly_scenario(scenario, gains, settings, [&](const FlightSample& sample) {
      samples.push_back(flight_column_values(sample));
    });
  }
  summary["version"] = git_revision();
  py::dict out = to_python(summary);
  const auto& columns = flight_columns();
  for (std::size_t c = 0; c < columns.size(); ++c) {
    Float64Array column(static_cast<py::ssize_t>(samples.size()));
    double* data = column.mutable_data();
    for (std::size_t i = 0; i < samples.size(); ++i) data[i] = samples[i][c];
    out[columns[c]] = column;
  }
  return out;
}

py::object held_out(const py::handle& problem, const py::handle& x_value) {
  std::string name;
  ModelSettings settings;
  NamedProblem made;
  const NamedProblem* named = named_problem_of(problem, name, settings);
  if (!named) {
    if (!py::isinstance<py::str>(problem))
      throw py::type_error("problem must be a quadtune.Problem or a problem's name");
    name = problem.cast<std::string>();
    made = make_named_problem(name);
    named = &made;
  }
  if (!named->quadrotor)
    throw std::invalid_argument("held_out needs a quadrotor problem; " + name +
                                " is a test function");
  const Float64Array x = float64_array(x_value, 1, "x");
  const std::size_t dimension = named->problem.dimension();
  if (static_cast<std::size_t>(x.size()) != dimension)
    throw std::invalid_argument("x must have " + std::to_string(dimension) + " coordinates, got " +
                                std::to_string(x.size()));
  const std::span<const double> point(x.data(), dimension);
  if (const std::string error = points_error(point, dimension, {}, {}, "x", true); !error.empty())
    throw std::invalid_argument(error);
  nlohmann::ordered_json record;
  {
    const py::gil_scoped_release release;
    record = held_out_record(*named->quadrotor, point);
  }
  return to_python(record);
}

}  // namespace

void bind_flights(py::module_& m) {
  m.def("simulate", &simulate, py::arg("scenario"), py::arg("gains") = "paper",
        py::arg("settings") = py::none(), R"doc(
One flight of `scenario` under the 12 shared-layout gains ('paper', a comma-separated str as
--gains takes, or 12 numbers) with model settings {name: value}: the fields of
`quadtune simulate --json` (scenario, J, rmse, diverged, t_fail, steps, planned_steps, T, dt,
gains, metrics, version) and each column of its --csv (t, x, y, z, ..., psi_rate_m) as a float64
array, one value per sample.)doc");
  m.def("held_out", &held_out, py::arg("problem"), py::arg("x"), R"doc(
The held-out test of the point x of a quadrotor problem (a quadtune.Problem, whose settings it
flies on top of, or a name): the `held_out` field of a result record (docs/model.md section 10).)doc");
}

}  // namespace quadtune::python
