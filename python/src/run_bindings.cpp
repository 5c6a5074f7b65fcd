// quadtune.minimize(): one C++ optimizer on one problem, as `quadtune tune --json` runs it
// (campaign/tuning_run.h), returning the same result record (campaign/result_record.h).

#include <pybind11/pybind11.h>

#include <string>

#include "bindings.h"
#include "conversions.h"
#include "quadtune/campaign/campaign_config.h"
#include "quadtune/campaign/result_record.h"
#include "quadtune/campaign/tuning_run.h"
#include "quadtune/optimizers/registry.h"

namespace quadtune::python {
namespace {

py::object minimize(const std::string& optimizer_name, const py::handle& problem,
                    const py::handle& budget_value, const py::handle& seed_value,
                    const py::handle& options) {
  std::string name;
  ModelSettings settings;
  if (!named_problem_of(problem, name, settings)) {
    if (!py::isinstance<py::str>(problem))
      throw py::type_error("problem must be a quadtune.Problem or a problem's name");
    name = problem.cast<std::string>();
  }
  const std::uint64_t budget = integer_from(budget_value, "budget", 1, kMaxBudget);
  const std::uint64_t seed = integer_from(seed_value, "seed", 0, UINT64_MAX);
  static const OptimizerRegistry registry = builtin_optimizers();
  const Optimizer optimizer = registry.make(optimizer_name, options_from(options));
  nlohmann::ordered_json record;
  {
    const py::gil_scoped_release release;
    const TuningRun run = run_tuning(optimizer, name, settings, budget, seed);
    record = result_record(run.summary, run.extras);
  }
  return to_python(record);
}

}  // namespace

void bind_runs(py::module_& m) {
  m.def("_minimize", &minimize, py::arg("optimizer"), py::arg("problem"), py::arg("budget"),
        py::arg("seed"), py::arg("options") = py::none());
}

}  // namespace quadtune::python
