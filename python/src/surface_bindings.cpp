// femesh.Surface, femesh.read_surface, femesh.sample_phalanx.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "femesh/core/error.hpp"
#include "femesh/surface/diagnose_surface.hpp"
#include "femesh/surface/read_surface.hpp"
#include "femesh/surface/sample_phalanx.hpp"
#include "femesh/surface/signed_volume.hpp"
#include "json_bridge.hpp"

namespace femesh::python {

std::string path_string(const py::handle& path) {
  if (py::isinstance<py::str>(path)) return path.cast<std::string>();
  if (PyObject_HasAttrString(path.ptr(), "__fspath__")) {
    return py::module_::import("os").attr("fspath")(path).cast<std::string>();
  }
  throw InputError("path", "expected a str or os.PathLike");
}

namespace {

using SurfacePtr = std::shared_ptr<SurfaceData>;

// Copies (#P, 3) float and (#T, 3) int arrays into a surface, checking shapes
// and indices: the library takes them as valid.
SurfacePtr surface_from_arrays(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& p,
    const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& t) {
  if (p.ndim() != 2 || p.shape(1) != 3)
    throw InputError("points", "expected an array of shape (N, 3)");
  if (t.ndim() != 2 || t.shape(1) != 3)
    throw InputError("triangles", "expected an array of shape (M, 3)");
  auto s = std::make_shared<SurfaceData>();
  const auto pv = p.unchecked<2>();
  const auto tv = t.unchecked<2>();
  s->surface.points.resize(static_cast<size_t>(p.shape(0)));
  for (py::ssize_t i = 0; i < p.shape(0); ++i) {
    const Vec3 x(pv(i, 0), pv(i, 1), pv(i, 2));
    if (!x.allFinite()) throw InputError("points", "row " + std::to_string(i) + " is not finite");
    s->surface.points[static_cast<size_t>(i)] = x;
  }
  s->surface.triangles.resize(static_cast<size_t>(t.shape(0)));
  for (py::ssize_t i = 0; i < t.shape(0); ++i) {
    for (int k = 0; k < 3; ++k) {
      const std::int64_t v = tv(i, k);
      if (v < 0 || v >= p.shape(0)) {
        throw InputError("triangles", "row " + std::to_string(i) + " refers to point " +
                                          std::to_string(v) + ", outside 0.." +
                                          std::to_string(p.shape(0) - 1));
      }
      s->surface.triangles[static_cast<size_t>(i)][static_cast<size_t>(k)] = static_cast<Index>(v);
    }
  }
  return s;
}

}  // namespace

void bind_surface(py::module_& m) {
  py::class_<SurfaceData, SurfacePtr>(m, "Surface")
      .def(py::init(&surface_from_arrays), py::arg("points"), py::arg("triangles"))
      .def_property_readonly("points",
                             [](py::object self) {
                               const auto& s = self.cast<const SurfaceData&>().surface;
                               return readonly_view(s.points.empty() ? nullptr : s.points[0].data(),
                                                    s.points.size(), 3, self);
                             })
      .def_property_readonly("triangles",
                             [](py::object self) {
                               const auto& s = self.cast<const SurfaceData&>().surface;
                               return readonly_view(
                                   s.triangles.empty() ? nullptr : s.triangles[0].data(),
                                   s.triangles.size(), 3, self);
                             })
      .def_property_readonly("path", [](const SurfaceData& s) { return s.path; })
      .def_property_readonly("scale", [](const SurfaceData& s) { return s.scale; })
      .def_property_readonly("volume",
                             [](const SurfaceData& s) { return signed_volume(s.surface); })
      .def("diagnose",
           [](const SurfaceData& s) { return to_python(to_json(diagnose_surface(s.surface))); })
      .def_property_readonly("clean", [](const SurfaceData& s) {
        py::dict d;
        d["num_input_points"] = s.clean.num_input_points;
        d["num_input_cells"] = s.clean.num_input_cells;
        d["num_welded_points"] = s.clean.num_welded_points;
        d["num_dropped_triangles"] = s.clean.num_dropped_triangles;
        d["num_split_polygons"] = s.clean.num_split_polygons;
        d["weld_tolerance"] = s.clean.weld_tolerance;
        return d;
      });

  m.def(
      "read_surface",
      [](const py::object& path, double scale) {
        auto s = std::make_shared<SurfaceData>();
        s->path = path_string(path);
        s->scale = scale;
        LoadedSurface loaded;
        {
          py::gil_scoped_release release;
          loaded = read_surface(s->path, {.scale = scale});
        }
        s->surface = std::move(loaded.surface);
        s->clean = loaded.clean;
        return s;
      },
      py::arg("path"), py::arg("scale") = 1.0);

  m.def(
      "sample_phalanx",
      [](double length, int resolution) {
        auto s = std::make_shared<SurfaceData>();
        s->surface = make_sample_phalanx({.length = length, .resolution = resolution});
        return s;
      },
      py::arg("length") = SamplePhalanxOptions{}.length,
      py::arg("resolution") = SamplePhalanxOptions{}.resolution);
}

}  // namespace femesh::python
