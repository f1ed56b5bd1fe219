// Values between Python and the library's JSON (nlohmann::json): the options,
// edits, model definitions and summaries the library already reads and writes
// as JSON cross as Python dicts, lists, numbers, strings, bools and None.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace femesh::python {

namespace py = pybind11;

py::object to_python(const nlohmann::json& j);
// Throws InputError(where, ...) for a value JSON cannot hold (a set, an object).
// numpy scalars and sequences are converted as their Python values.
nlohmann::json to_json_value(const py::handle& value, const std::string& where);

}  // namespace femesh::python
