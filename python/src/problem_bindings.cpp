// quadtune.Problem: a named problem (problems/problem_registry.h) with its model settings and an
// optional budget. p(x) and p.evaluate(X) are the objective and the batch objective that the
// C++ optimizers see, so every value is the one `quadtune tune` computes for that point, bit for
// bit (problems/quadrotor_batch.h: a point's J does not depend on its lane or companions).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <exception>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bindings.h"
#include "conversions.h"
#include "parallel_rows.h"
#include "quadtune/campaign/campaign_config.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/reports/reference_optima.h"

namespace quadtune::python {
namespace {

constexpr int kMostThreads = 1024;

Float64Array read_only_copy(const std::vector<double>& values) {
  Float64Array out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  out.attr("setflags")(py::arg("write") = false);
  return out;
}

[[noreturn]] void raise_budget_exhausted(std::size_t budget, const Float64Array& values) {
  const py::object type = py::module_::import("quadtune._errors").attr("BudgetExhausted");
  const py::object error =
      type("the budget of " + std::to_string(budget) + " evaluations is spent (the first " +
               std::to_string(values.size()) + " points were evaluated)",
           values);
  PyErr_SetObject(type.ptr(), error.ptr());
  throw py::error_already_set();
}

class PythonProblem {
 public:
  PythonProblem(const std::string& name, const py::object& settings, const py::object& budget)
      : settings_(settings_from(settings)), named_(make_named_problem(name, settings_)) {
    if (!budget.is_none()) budget_ = integer_from(budget, "budget", 1, kMaxBudget);
    if (const auto reference = reports::ReferenceOptima::builtin().find(name))
      f_ref_ = reference->f_ref;
    lower_ = read_only_copy(problem().lower);
    upper_ = read_only_copy(problem().upper);
  }

  const Problem& problem() const { return named_.problem; }
  const ModelSettings& settings() const { return settings_; }
  const NamedProblem& named() const { return named_; }
  std::size_t dimension() const { return problem().dimension(); }
  std::optional<double> f_ref() const { return f_ref_; }
  const Float64Array& lower() const { return lower_; }
  const Float64Array& upper() const { return upper_; }
  std::size_t evaluations() const { return evaluations_; }
  std::optional<std::size_t> budget() const { return budget_; }
  std::optional<std::size_t> remaining() const {
    if (!budget_) return std::nullopt;
    return *budget_ - evaluations_;
  }

  double call(const py::handle& x) {
    const Float64Array point = checked_points(x, 1, "x", problem().lower, problem().upper);
    const std::span<const double> coordinates(point.data(), dimension());
    if (reserve(1) == 0) raise_budget_exhausted(*budget_, Float64Array(0));
    try {
      if (!named_.quadrotor) return problem().objective(coordinates);  // nanoseconds: keep the GIL
      const py::gil_scoped_release release;
      return problem().objective(coordinates);
    } catch (...) {
      evaluations_ -= 1;
      throw;
    }
  }

  Float64Array evaluate(const py::handle& x, int threads) {
    if (threads < 1 || threads > kMostThreads)
      throw std::invalid_argument("threads must be from 1 to " + std::to_string(kMostThreads) +
                                  ", got " + std::to_string(threads));
    const Float64Array points = checked_points(x, 2, "X", problem().lower, problem().upper);
    const std::size_t count = static_cast<std::size_t>(points.shape(0));
    const std::span<const double> coordinates(points.data(), count * dimension());
    const std::size_t fit = reserve(count);
    Float64Array values(static_cast<py::ssize_t>(fit));
    const std::span<double> out(values.mutable_data(), fit);  // with the GIL
    try {
      const py::gil_scoped_release release;
      evaluate_rows(problem(), PointSet{coordinates.first(fit * dimension()), dimension()}, out,
                    static_cast<std::size_t>(threads));
    } catch (...) {
      evaluations_ -= fit;
      throw;
    }
    if (fit < count) raise_budget_exhausted(*budget_, values);
    return values;
  }

 private:
  // Counts up to `count` evaluations against the budget, with the GIL held, before any runs:
  // Python threads that evaluate at once never overspend it. Returns how many fit.
  std::size_t reserve(std::size_t count) {
    const std::size_t fit = budget_ ? std::min(count, *budget_ - evaluations_) : count;
    evaluations_ += fit;
    return fit;
  }

  ModelSettings settings_;
  NamedProblem named_;
  std::optional<std::size_t> budget_;
  std::optional<double> f_ref_;
  std::size_t evaluations_ = 0;
  Float64Array lower_, upper_;
};

}  // namespace

// For held_out() and minimize(): a Problem's name, settings and quadrotor problem.
const NamedProblem* named_problem_of(const py::handle& problem, std::string& name,
                                     ModelSettings& settings) {
  if (!py::isinstance<PythonProblem>(problem)) return nullptr;
  const PythonProblem& p = problem.cast<const PythonProblem&>();
  name = p.problem().name;
  settings = p.settings();
  return &p.named();
}

void bind_problem(py::module_& m) {
  py::class_<PythonProblem>(m, "Problem", R"doc(
A quadtune problem by name, as `quadtune list` names them ("step", "robust:step", "sphere:10"),
with model settings {name: value} as `--set name=value` takes them, and optionally a budget of
evaluations, past which evaluating raises quadtune.BudgetExhausted.)doc")
      .def(py::init<const std::string&, const py::object&, const py::object&>(), py::arg("name"),
           py::arg("settings") = py::none(), py::arg("budget") = py::none())
      .def_property_readonly("name", [](const PythonProblem& p) { return p.problem().name; })
      .def_property_readonly("dimension", &PythonProblem::dimension)
      .def_property_readonly("lower", &PythonProblem::lower, "the box's lower bounds (read-only)")
      .def_property_readonly("upper", &PythonProblem::upper, "the box's upper bounds (read-only)")
      .def_property_readonly("f_ref", &PythonProblem::f_ref,
                             "the best J known (configs/reference_optima.json), or None")
      .def_property_readonly(
          "settings", [](const PythonProblem& p) { return to_python(to_json(p.settings())); })
      .def_property_readonly("evaluations", &PythonProblem::evaluations)
      .def_property_readonly("budget", &PythonProblem::budget)
      .def_property_readonly("remaining", &PythonProblem::remaining)
      .def("__call__", &PythonProblem::call, py::arg("x"), R"doc(
f(x) at one point x of `dimension` coordinates inside the box; counts one evaluation.)doc")
      .def("evaluate", &PythonProblem::evaluate, py::arg("X"), py::arg("threads") = 1, R"doc(
f at every row of X, shape (n, dimension), as an array of n values, each the value p(x) gives
for that row, bit for bit. The rows fill the SIMD lanes; with threads > 1 they are split into
that many parts (whole lanes each), one std::thread each. A C-contiguous float64 X is read in
place; any other real array is converted to one first (a copy). The GIL is released while the
rows fly. Past the budget, the rows that fit are evaluated and BudgetExhausted raised, with
their values in its `values`.)doc")
      .def("__repr__", [](const PythonProblem& p) {
        return "quadtune.Problem('" + p.problem().name +
               "', dimension=" + std::to_string(p.dimension()) + ")";
      });
}

}  // namespace quadtune::python
