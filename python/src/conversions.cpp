#include "conversions.h"

#include <cmath>
#include <stdexcept>

#include "quadtune/optimizers/point_checks.h"

namespace quadtune::python {
namespace {

bool aligned(const py::array& array) {
  return (array.flags() & py::detail::npy_api::NPY_ARRAY_ALIGNED_) != 0;
}

std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < array.ndim(); ++i)
    text += (i ? ", " : "") + std::to_string(array.shape(i));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

std::string type_name(const py::handle& value) {
  return py::str(py::type::of(value).attr("__name__")).cast<std::string>();
}

// {key: value} as (key, text) pairs; None gives none. `what` names the argument.
std::vector<std::pair<std::string, std::string>> assignments(const py::handle& mapping,
                                                             const std::string& what) {
  std::vector<std::pair<std::string, std::string>> out;
  if (mapping.is_none()) return out;
  if (!py::isinstance<py::dict>(mapping))
    throw py::type_error(what + " must be a dict {name: value}, got " + type_name(mapping));
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(mapping)) {
    if (!py::isinstance<py::str>(key))
      throw py::type_error(what + " keys must be str, got " + type_name(key));
    const std::string name = key.cast<std::string>();
    out.emplace_back(name, value_text(value, what + " '" + name + "'"));
  }
  return out;
}

}  // namespace

std::string value_text(const py::handle& value, const std::string& what) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (PyIndex_Check(value.ptr()))
    return py::str(py::int_(py::reinterpret_borrow<py::object>(value)));
  if (PyFloat_Check(value.ptr()) || py::hasattr(value, "__float__"))
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(value)));
  throw py::type_error(what + " must be a number, a str or a bool, got " + type_name(value));
}

std::uint64_t integer_from(const py::handle& value, const std::string& what, std::uint64_t minimum,
                           std::uint64_t maximum) {
  if (py::isinstance<py::bool_>(value) || !PyIndex_Check(value.ptr()))
    throw py::type_error(what + " must be an int, got " + type_name(value));
  const py::int_ number(py::reinterpret_borrow<py::object>(value));
  if (number < py::int_(minimum) || number > py::int_(maximum))
    throw std::invalid_argument(what + " must be an integer from " + std::to_string(minimum) +
                                " to " + std::to_string(maximum) + ", got " +
                                std::string(py::str(py::handle(number))));
  return number.cast<std::uint64_t>();
}

ModelSettings settings_from(const py::handle& settings) {
  ModelSettings out;
  for (const auto& [name, text] : assignments(settings, "settings")) set_setting(out, name, text);
  if (const std::string error = validate(out); !error.empty()) throw std::invalid_argument(error);
  return out;
}

std::vector<OptionAssignment> options_from(const py::handle& options) {
  return assignments(options, "options");
}

py::object to_python(const nlohmann::ordered_json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

Float64Array float64_array(const py::handle& values, int dimensions, const char* what) {
  // The common case first, without numpy's conversion machinery (most of p(x)'s overhead).
  if (py::isinstance<Float64Array>(values)) {
    auto array = py::reinterpret_borrow<Float64Array>(values);
    if (array.ndim() == dimensions && aligned(array)) return array;
  }
  const py::array array = py::array::ensure(values);
  if (!array)
    throw py::type_error(std::string(what) + " must be an array of numbers, got " +
                         type_name(values));
  const char kind = array.dtype().kind();
  if (!(kind == 'b' || kind == 'i' || kind == 'u' || (kind == 'f' && array.itemsize() <= 8)))
    throw py::type_error(std::string(what) + " must hold real numbers (float64), got dtype " +
                         py::str(array.dtype()).cast<std::string>());
  if (array.ndim() != dimensions)
    throw std::invalid_argument(
        std::string(what) + " must have " +
        (dimensions == 1 ? "1 dimension (one point)" : "2 dimensions (one point per row)") +
        ", got shape " + shape_text(array));
  if (aligned(array) && py::isinstance<Float64Array>(array))
    return py::reinterpret_borrow<Float64Array>(array);
  auto converted = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!converted) throw py::type_error(std::string(what) + " does not convert to float64");
  return py::reinterpret_steal<Float64Array>(converted.release());
}

Float64Array checked_points(const py::handle& values, int dimensions, const char* what,
                            const std::vector<double>& lower, const std::vector<double>& upper) {
  Float64Array points = float64_array(values, dimensions, what);
  const std::size_t dimension = lower.size();
  const std::size_t given = static_cast<std::size_t>(points.shape(dimensions - 1));
  if (given != dimension)
    throw std::invalid_argument(std::string(what) + " must have " + std::to_string(dimension) +
                                (dimensions == 1 ? " coordinates" : " columns") +
                                " (the problem's dimension), got " + std::to_string(given));
  const std::string error =
      points_error(std::span<const double>(points.data(), static_cast<std::size_t>(points.size())),
                   dimension, lower, upper, what, dimensions == 1);
  if (!error.empty()) throw std::invalid_argument(error);
  return points;
}

}  // namespace quadtune::python
