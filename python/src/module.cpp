// The extension module quadtune._quadtune (python/quadtune/__init__.py re-exports it; see
// docs/python.md).

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.h"
#include "quadtune/campaign/version.h"
#include "quadtune/optimizers/registry.h"
#include "quadtune/optimizers/test_functions.h"
#include "quadtune/problems/problem_registry.h"

namespace {

namespace py = pybind11;

// The names `quadtune list` shows: each quadrotor problem, then each test-function family as
// "sphere:N" (N the dimension).
std::vector<std::string> problem_names() {
  std::vector<std::string> names;
  for (const quadtune::TuningProblemDefinition& d : quadtune::quadrotor_problem_definitions())
    names.push_back(d.name);
  for (const std::string& family : quadtune::test_function_families())
    names.push_back(family + ":N");
  return names;
}

// Every optimizer's name, a family's as its pattern ("nlopt:<ALGORITHM>") followed by the members
// it lists ("pagmo:de", ...).
std::vector<std::string> optimizer_names() {
  std::vector<std::string> names;
  for (const quadtune::OptimizerInfo& info : quadtune::builtin_optimizers().list()) {
    names.push_back(info.name);
    for (const quadtune::OptimizerInfo& member : info.members) names.push_back(member.name);
  }
  return names;
}

}  // namespace

PYBIND11_MODULE(_quadtune, m) {
  m.doc() = "quadtune's problems, flights and optimizers (docs/python.md)";
  m.attr("__version__") = QUADTUNE_VERSION;
  m.attr("revision") = quadtune::git_revision();
  m.def("problems", &problem_names, "The problems' names, as `quadtune list` shows them");
  m.def("optimizers", &optimizer_names, "The optimizers' names, as `quadtune list` shows them");
  quadtune::python::bind_problem(m);
  quadtune::python::bind_flights(m);
  quadtune::python::bind_runs(m);
}
