#pragma once

// The pieces of the extension module quadtune._quadtune (module.cpp), one file each.

#include <pybind11/pybind11.h>

#include <string>

#include "quadtune/problems/model_settings.h"
#include "quadtune/problems/problem_registry.h"

namespace quadtune::python {

void bind_problem(pybind11::module_& m);  // Problem (problem_bindings.cpp)
void bind_flights(pybind11::module_& m);  // simulate, held_out (flight_bindings.cpp)
void bind_runs(pybind11::module_& m);     // minimize (run_bindings.cpp)

// The name, settings and problem of a quadtune.Problem; null when `problem` is not one.
const NamedProblem* named_problem_of(const pybind11::handle& problem, std::string& name,
                                     ModelSettings& settings);

}  // namespace quadtune::python
