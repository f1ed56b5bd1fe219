// femesh._femesh: the compiled half of `import femesh` (python/femesh/__init__.py
// is the other, and the documented interface).
//
// Errors: the library's InputError (bad input: a file, an option, an edit)
// becomes femesh.Error, a ValueError whose message is the library's one line
// ("bone.stl: no triangles") and whose .where and .reason are its two parts.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "femesh/core/error.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_femesh, m) {
  m.doc() = "femesh's library, compiled (use the femesh package, not this module)";
  // Kept for the life of the interpreter: the translator below raises it.
  static py::handle error_type =
      py::exception<femesh::InputError>(m, "Error", PyExc_ValueError).release();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const femesh::InputError& e) {
      py::object error = py::reinterpret_borrow<py::object>(error_type)(e.what());
      error.attr("where") = e.where();
      error.attr("reason") = e.reason();
      PyErr_SetObject(error_type.ptr(), error.ptr());
    }
  });
  femesh::python::bind_surface(m);
  femesh::python::bind_mesh(m);
  femesh::python::bind_project(m);
  femesh::python::bind_materials(m);
}
