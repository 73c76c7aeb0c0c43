#include "python/src/python_json.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include <pybind11/numpy.h>

#include "core/invalid_argument.h"
#include "core/job/json_text.h"

namespace foid::python {
namespace py = pybind11;
using nlohmann::json;

namespace {

std::string MemberPath(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string ElementPath(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

json FiniteNumber(double value, const std::string& path) {
  // ParseJsonText's rule for 1e400: JSON has no infinity or NaN, and foid would read it so.
  Require(std::isfinite(value), path.empty() ? "(document)" : path,
          "must be a finite number within the range of a double (got " + FormatValue(value) + ")");
  return value;
}

// A Python int: int64 when it fits, uint64 above, a double beyond (as a JSON parser reads an
// integer literal too large for either), refused beyond a double.
json IntegerFromPython(py::handle value, const std::string& path) {
  int overflow = 0;
  const long long signed_value = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
  if (overflow == 0) return static_cast<std::int64_t>(signed_value);
  if (overflow > 0) {
    const unsigned long long unsigned_value = PyLong_AsUnsignedLongLong(value.ptr());
    if (!PyErr_Occurred()) return static_cast<std::uint64_t>(unsigned_value);
    PyErr_Clear();
  }
  const double as_double = PyLong_AsDouble(value.ptr());
  if (PyErr_Occurred()) {  // OverflowError: beyond a double
    PyErr_Clear();
    return FiniteNumber(std::numeric_limits<double>::infinity(), path);
  }
  return FiniteNumber(as_double, path);
}

// A numpy array of a numeric or boolean dtype, element by element in C order.
template <class Element>
json ArrayFromBuffer(const py::array_t<Element, py::array::c_style | py::array::forcecast>& array,
                     const std::string& path) {
  const py::ssize_t dimensions = array.ndim();
  const Element* data = array.data();
  std::size_t next = 0;
  const auto build = [&](auto& self, py::ssize_t axis, const std::string& here) -> json {
    json result = json::array();
    for (py::ssize_t i = 0; i < array.shape(axis); ++i) {
      const std::string element = ElementPath(here, static_cast<std::size_t>(i));
      if (axis + 1 < dimensions) {
        result.push_back(self(self, axis + 1, element));
      } else if constexpr (std::is_floating_point_v<Element>) {
        result.push_back(FiniteNumber(static_cast<double>(data[next++]), element));
      } else {
        result.push_back(data[next++]);
      }
    }
    return result;
  };
  if (dimensions == 0) {
    if constexpr (std::is_floating_point_v<Element>) return FiniteNumber(static_cast<double>(*data), path);
    else return *data;
  }
  return build(build, 0, path);
}

json NumpyArray(py::array array, const std::string& path) {
  switch (array.dtype().kind()) {
    case 'f': return ArrayFromBuffer<double>(array, path);
    case 'i': return ArrayFromBuffer<std::int64_t>(array, path);
    case 'u': return ArrayFromBuffer<std::uint64_t>(array, path);
    case 'b': return ArrayFromBuffer<bool>(array, path);
    default: return JsonFromPython(array.attr("tolist")(), path);  // strings, objects
  }
}

json Convert(py::handle value, const std::string& path, int depth) {
  const auto container = [&] {
    // ParseJsonText's bound, so that a dict foid.run accepts is a file foid run accepts.
    Require(depth < kMaximumJsonDepth, "(document)",
            "must nest at most " + std::to_string(kMaximumJsonDepth) + " arrays and objects");
  };
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return IntegerFromPython(value, path);
  if (py::isinstance<py::float_>(value)) return FiniteNumber(value.cast<double>(), path);
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    container();
    json object = json::object();
    for (const auto& [key, member] : value.cast<py::dict>()) {
      Require(py::isinstance<py::str>(key), path.empty() ? "(document)" : path,
              "must have string keys (got " + py::repr(key).cast<std::string>() + ")");
      const std::string name = key.cast<std::string>();
      object[name] = Convert(member, MemberPath(path, name), depth + 1);
    }
    return object;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    container();
    json array = json::array();
    std::size_t index = 0;
    for (const py::handle element : value) {
      array.push_back(Convert(element, ElementPath(path, index), depth + 1));
      ++index;
    }
    return array;
  }
  if (py::isinstance<py::array>(value)) {
    const py::array array = py::reinterpret_borrow<py::array>(value);
    Require(depth + array.ndim() <= kMaximumJsonDepth, "(document)",
            "must nest at most " + std::to_string(kMaximumJsonDepth) + " arrays and objects");
    return NumpyArray(array, path);
  }
  // numpy scalars (np.float32, np.int64, np.bool_) and other numbers: by what they convert to.
  if (py::hasattr(value, "dtype") && py::hasattr(value, "item"))
    return Convert(value.attr("item")(), path, depth);
  if (PyIndex_Check(value.ptr())) {
    const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
    if (!index) throw py::error_already_set();  // its __index__ raised
    return IntegerFromPython(index, path);
  }
  if (py::hasattr(value, "__float__"))
    return FiniteNumber(py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>(), path);
  throw InvalidArgument(path.empty() ? "(document)" : path,
                        "must be a JSON value: a dict, list, numpy array, str, number, bool or "
                        "None (got " + py::str(value.get_type().attr("__name__")).cast<std::string>() + ")");
}

// The shape of an array whose leaves are all numbers, all at the same depth and at equal
// lengths along each axis; false for anything else (and for an empty array anywhere in it).
bool NumericShape(const json& array, std::size_t axis, std::vector<std::size_t>& shape,
                  bool& any_float) {
  if (array.empty()) return false;
  if (shape.size() == axis) shape.push_back(array.size());
  else if (shape[axis] != array.size()) return false;
  for (const json& element : array) {
    if (element.is_array()) {
      if (!NumericShape(element, axis + 1, shape, any_float)) return false;
    } else if (!element.is_number() || shape.size() != axis + 1) {
      return false;  // a leaf that is no number, or one above a deeper axis seen before
    } else {
      any_float = any_float || element.is_number_float();
    }
  }
  return true;
}

// Whether every leaf is `depth` arrays down: NumericShape refuses a leaf that comes after a
// deeper row, not a deeper row that comes after a leaf ([[1, 2], [[3], [4]]]).
bool LeavesAtDepth(const json& array, std::size_t depth) {
  for (const json& element : array)
    if (element.is_array() ? depth == 1 || !LeavesAtDepth(element, depth - 1) : depth != 1) return false;
  return true;
}

template <class Element>
py::object NumericArray(const json& array, const std::vector<std::size_t>& shape) {
  py::array_t<Element> result(std::vector<py::ssize_t>(shape.begin(), shape.end()));
  Element* out = result.mutable_data();
  const auto fill = [&](auto& self, const json& node) -> void {
    if (!node.is_array()) {
      *out++ = node.get<Element>();
      return;
    }
    for (const json& element : node) self(self, element);
  };
  fill(fill, array);
  return result;
}

}  // namespace

json JsonFromPython(py::handle value, const std::string& path) { return Convert(value, path, 0); }

py::object PythonFromJson(const json& value) {
  switch (value.type()) {
    case json::value_t::null: return py::none();
    case json::value_t::boolean: return py::bool_(value.get<bool>());
    case json::value_t::number_integer: return py::int_(value.get<std::int64_t>());
    case json::value_t::number_unsigned: return py::int_(value.get<std::uint64_t>());
    case json::value_t::number_float: return py::float_(value.get<double>());
    case json::value_t::string: return py::str(value.get_ref<const std::string&>());
    case json::value_t::object: {
      py::dict object;
      for (const auto& [key, member] : value.items()) object[py::str(key)] = PythonFromJson(member);
      return object;
    }
    case json::value_t::array: {
      std::vector<std::size_t> shape;
      bool any_float = false;
      if (NumericShape(value, 0, shape, any_float) && LeavesAtDepth(value, shape.size()))
        return any_float ? NumericArray<double>(value, shape) : NumericArray<std::int64_t>(value, shape);
      py::list list;
      for (const json& element : value) list.append(PythonFromJson(element));
      return list;
    }
    case json::value_t::binary:
    case json::value_t::discarded: break;
  }
  return py::none();
}

}  // namespace foid::python
