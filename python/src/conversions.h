#pragma once

// Python values to quadtune's and back, for every binding, with the command line's messages:
// a std::invalid_argument arrives in Python as ValueError, a pybind11::type_error as TypeError.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/optimizers/registry.h"
#include "quadtune/problems/model_settings.h"

namespace quadtune::python {

namespace py = pybind11;

using Float64Array = py::array_t<double, py::array::c_style>;

// A Python value as the text `--set name=value` and `--option name.key=value` take: a bool as
// true or false, an int in decimal, a float as repr() (which reads back exactly), a str as it is.
// Throws TypeError for anything else.
std::string value_text(const py::handle& value, const std::string& what);

// An int (or numpy integer) in [minimum, maximum], as `what` (e.g. "budget"); throws TypeError
// for another type and ValueError outside the range.
std::uint64_t integer_from(const py::handle& value, const std::string& what, std::uint64_t minimum,
                           std::uint64_t maximum);

// The model settings {name: value} (None: the defaults), each set as `--set` sets it, then
// validated as a whole.
ModelSettings settings_from(const py::handle& settings);

// An optimizer's options {key: value} (None: none) as `--option` assignments.
std::vector<OptionAssignment> options_from(const py::handle& options);

// A JSON value as Python objects (dict, list, float, int, str, bool, None), through json.loads,
// which reads nlohmann's round-trip numbers back exactly.
py::object to_python(const nlohmann::ordered_json& value);

// `values` (an array, a list, ...) as a C-contiguous float64 array of `dimensions` dimensions:
// the array itself when it is one already (no copy), else a converted copy (another dtype that
// converts exactly, such as int or float32, or a non-contiguous view). Throws TypeError for
// values that are not real numbers and ValueError for another number of dimensions.
Float64Array float64_array(const py::handle& values, int dimensions, const char* what);

// `values` as points of lower.size() coordinates each: one point (`dimensions` 1, x) or one per
// row (`dimensions` 2, X), as float64_array gives them, every coordinate finite and inside
// [lower, upper] (points_error of optimizers/point_checks.h, which the python: cells' points go
// through in the tool); throws ValueError naming what is not. python/quadtune/_cell.py converts
// its points with the same messages.
Float64Array checked_points(const py::handle& values, int dimensions, const char* what,
                            const std::vector<double>& lower, const std::vector<double>& upper);

}  // namespace quadtune::python
