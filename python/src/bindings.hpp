// What the binding files share: the objects Python holds, the array views and
// the registration functions of each area (module.cpp calls them).
//
// A Python Surface or HexMesh owns its library value through a shared_ptr;
// its numpy arrays are read-only views of that value's memory (no copy), each
// keeping its owner alive. Read-only, because the mesh's quality, the
// surface's diagnosis and the writers all read the same arrays: a changed
// copy is made with numpy and given back through the constructors.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/quality/hex_quality.hpp"
#include "femesh/surface/clean_surface.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh::python {

namespace py = pybind11;

struct SurfaceData {
  TriangleSurface surface;
  std::string path;  // the file it was read from, or "" (made in code or from arrays)
  double scale = 1.0;
  SurfaceCleanReport clean;
};

struct MeshData {
  HexMesh mesh;
  HexQuality quality;  // of mesh, as the pipeline measured it
  QualitySummary summary;
  std::vector<std::string> warnings;
  nlohmann::json report;                 // the run's summary (what --json prints), or null
  std::string heading;                   // the .inp heading, as the CLI writes it
  std::shared_ptr<SurfaceData> surface;  // for quadratic elements' mid-edge nodes; may be null
};

// A read-only numpy view of rows x cols items at data, owned by `owner`.
template <class T>
py::array_t<T> readonly_view(const T* data, std::size_t rows, std::size_t cols, py::handle owner) {
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(rows)};
  std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(cols * sizeof(T))};
  if (cols > 1) {
    shape.push_back(static_cast<py::ssize_t>(cols));
    strides.push_back(sizeof(T));
  }
  py::array_t<T> a(shape, strides, data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}
template <class T>
py::array_t<T> readonly_view(const std::vector<T>& v, py::handle owner) {
  return readonly_view(v.data(), v.size(), 1, owner);
}

// str or os.PathLike -> the path as a string.
std::string path_string(const py::handle& path);

void bind_surface(py::module_& m);
void bind_mesh(py::module_& m);
void bind_project(py::module_& m);
void bind_materials(py::module_& m);

// A Python HexMesh of a pipeline's result (mesh_bindings.cpp).
std::shared_ptr<MeshData> make_mesh_data(HexMesh mesh, HexQuality quality, QualitySummary summary,
                                         std::vector<std::string> warnings, nlohmann::json report,
                                         std::string heading, std::shared_ptr<SurfaceData> surface);

}  // namespace femesh::python
