#pragma once

// The one boundary between Python values and foid's JSON documents: a spec (dict, lists,
// numpy arrays and scalars) becomes the JSON the CLI would read from a file, and a result
// becomes a dict whose numeric arrays are numpy arrays.

#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace foid::python {

/// A spec value as JSON: dict (str keys) → object, list/tuple/numpy array → array, bool,
/// int (and numpy integers), float (and numpy floats), str, None. Throws InvalidArgument
/// naming the path ("plant.alpha", "data.u[3]") for anything else, a non-finite number
/// (JSON has none) or nesting deeper than a spec file may (core/job/json_text.h). `path` is
/// the path of `value` itself ("" for the document).
nlohmann::json JsonFromPython(pybind11::handle value, const std::string& path = "");

/// A result document as Python: objects → dict, strings, numbers, bools, null → None; an array
/// is a numpy array when it is rectangular and every leaf is a number (float64 when any leaf
/// is a floating-point number, int64 when all are integers), a list otherwise (an empty array
/// too: an empty list says nothing about what it would hold).
pybind11::object PythonFromJson(const nlohmann::json& value);

}  // namespace foid::python
