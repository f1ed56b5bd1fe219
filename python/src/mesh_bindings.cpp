// femesh.HexMesh, femesh.mesh (the CLI's `femesh mesh`), femesh.read_mesh.
#include <pybind11/stl.h>

#include <filesystem>
#include <optional>

#include "bindings.hpp"
#include "call_context.hpp"
#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/io/read_hex_mesh.hpp"
#include "femesh/io/write_by_extension.hpp"
#include "femesh/io/write_surface_mesh.hpp"
#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/mesh/result_json.hpp"
#include "femesh/project/meshing_keywords.hpp"
#include "femesh/project/project_json.hpp"
#include "femesh/surface/closest_point_index.hpp"
#include "json_bridge.hpp"

namespace femesh::python {

namespace {

using MeshPtr = std::shared_ptr<MeshData>;

nlohmann::json phases_json(const PhaseLog& log) {
  nlohmann::json j = nlohmann::json::object();
  for (const PhaseTime& p : log.phases()) j[p.name] = j.value(p.name, 0.0) + p.seconds;
  j["total"] = log.total_seconds();
  return j;
}

MeshPtr mesh_from_arrays(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& p,
    const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& h) {
  if (p.ndim() != 2 || p.shape(1) != 3)
    throw InputError("points", "expected an array of shape (N, 3)");
  if (h.ndim() != 2 || h.shape(1) != 8)
    throw InputError("hexes", "expected an array of shape (M, 8)");
  HexMesh mesh;
  const auto pv = p.unchecked<2>();
  const auto hv = h.unchecked<2>();
  mesh.nodes.resize(static_cast<size_t>(p.shape(0)));
  for (py::ssize_t i = 0; i < p.shape(0); ++i) {
    mesh.nodes[static_cast<size_t>(i)] = Vec3(pv(i, 0), pv(i, 1), pv(i, 2));
  }
  mesh.hexes.resize(static_cast<size_t>(h.shape(0)));
  for (py::ssize_t i = 0; i < h.shape(0); ++i) {
    for (int k = 0; k < 8; ++k) {
      const std::int64_t v = hv(i, k);
      if (v < 0 || v >= p.shape(0)) {
        throw InputError("hexes", "row " + std::to_string(i) + " refers to node " +
                                      std::to_string(v) + ", outside 0.." +
                                      std::to_string(p.shape(0) - 1));
      }
      mesh.hexes[static_cast<size_t>(i)][static_cast<size_t>(k)] = static_cast<Index>(v);
    }
  }
  HexQuality q = compute_hex_quality(mesh.nodes, mesh.hexes);
  QualitySummary s = summarize_quality(q);
  return make_mesh_data(std::move(mesh), std::move(q), s, {}, nullptr, "femesh mesh", nullptr);
}

// femesh.mesh's compiled half: the surface is already read and the keywords
// gathered (__init__.py). `options` holds any row of the options table
// (meshing_option_table.hpp): element_size, divisions, smooth, ...
MeshPtr mesh_surface_py(std::shared_ptr<SurfaceData> surface, const py::dict& options,
                        const std::string& method, const std::string& heading, py::object progress,
                        py::object threads) {
  nlohmann::json values = to_json_value(options, "options");
  if (find_meshing_option("method") != nullptr) {
    values["method"] = method;  // the table chooses the mesher
  } else if (method == "ogrid") {
    values["ogrid"] = true;
  } else if (method != "auto" && method != "block") {
    throw InputError("method", "unknown method \"" + method + "\"; valid: auto, block, ogrid");
  }
  MeshSurfaceOptions o;
  apply_meshing_keywords(values, o);
  CallContext call(std::move(progress), std::move(threads));
  MeshSurfaceResult r = call.run([&] { return mesh_surface(surface->surface, o, call.log()); });
  nlohmann::json report = result_json(r);
  report["command"] = "mesh";
  report["options"] = meshing_options_json(o, kAllScopes);
  report["phases"] = phases_json(call.log());
  return make_mesh_data(std::move(r.mesh), std::move(r.quality), r.summary, std::move(r.warnings),
                        std::move(report), heading, std::move(surface));
}

ElementType element_type_of(const std::string& name) {
  const std::optional<ElementType> type = element_type_from_name(name);
  if (!type) {
    throw InputError("element_type",
                     "unknown type \"" + name + "\"; valid: C3D8, C3D8R, C3D8I, C3D20, C3D20R");
  }
  return *type;
}

// Writes `path` by its extension, as `femesh mesh -o` does (io/write_by_extension.hpp).
void write_mesh_py(const MeshData& m, const py::object& path, const std::string& element_type) {
  const std::string out = path_string(path);
  const ElementType type = element_type_of(element_type);
  output_format_of_path(out);  // a bad extension fails before anything is done
  check_writable(out);
  py::gil_scoped_release release;
  // Quadratic elements put their boundary mid-edge nodes on the surface.
  std::optional<ClosestPointIndex> index;
  std::optional<SurfaceConstraint> constraint;
  if (nodes_per_element(type) == 20) {
    if (!m.surface) {
      throw InputError(element_type, "needs the surface the mesh was made from (mesh() gives it)");
    }
    index.emplace(m.surface->surface);
    constraint.emplace(SurfaceConstraint{m.surface->surface, *index});
  }
  std::optional<FeModel> model;
  write_mesh_by_extension(
      out, m.mesh, m.quality,
      {.heading = m.heading, .element_type = type, .surface = constraint ? &*constraint : nullptr},
      model);
}

// The exterior as a surface mesh (.inp S4/S3 shells, .stl, .vtp), as `--skin`.
void write_skin_py(const MeshData& m, const py::object& path, bool triangles) {
  const std::string out = path_string(path);
  check_writable(out);
  py::gil_scoped_release release;
  const FeModel model = one_part_model(m.mesh, {.heading = m.heading});
  write_surface_mesh(out, model, 0,
                     triangles ? SurfaceElementShape::triangles : SurfaceElementShape::quads);
}

py::dict quality_dict(py::object self) {
  const MeshData& m = self.cast<const MeshData&>();
  py::dict d;
  for (size_t i = 0; i < kHexMetrics.size(); ++i) {
    d[py::str(std::string(kHexMetricInfo[i].name))] = readonly_view(m.quality.values[i], self);
  }
  d["min_corner_det"] = readonly_view(m.quality.min_corner_det, self);
  d["min_jacobian_bound"] = readonly_view(m.quality.min_jacobian_bound, self);
  py::array_t<bool> valid(static_cast<py::ssize_t>(m.quality.num_hexes()));
  auto v = valid.mutable_unchecked<1>();
  for (size_t h = 0; h < m.quality.num_hexes(); ++h)
    v(static_cast<py::ssize_t>(h)) = m.quality.valid(h);
  d["valid"] = valid;
  d["summary"] = to_python(to_json(m.summary));
  return d;
}

}  // namespace

MeshPtr make_mesh_data(HexMesh mesh, HexQuality quality, QualitySummary summary,
                       std::vector<std::string> warnings, nlohmann::json report,
                       std::string heading, std::shared_ptr<SurfaceData> surface) {
  auto m = std::make_shared<MeshData>();
  m->mesh = std::move(mesh);
  m->quality = std::move(quality);
  m->summary = summary;
  m->warnings = std::move(warnings);
  m->report = std::move(report);
  m->heading = std::move(heading);
  m->surface = std::move(surface);
  return m;
}

void bind_mesh(py::module_& m) {
  py::class_<MeshData, MeshPtr>(m, "HexMesh")
      .def(py::init(&mesh_from_arrays), py::arg("points"), py::arg("hexes"))
      .def_property_readonly("points",
                             [](py::object self) {
                               const HexMesh& h = self.cast<const MeshData&>().mesh;
                               return readonly_view(h.nodes.empty() ? nullptr : h.nodes[0].data(),
                                                    h.nodes.size(), 3, self);
                             })
      .def_property_readonly("hexes",
                             [](py::object self) {
                               const HexMesh& h = self.cast<const MeshData&>().mesh;
                               return readonly_view(h.hexes.empty() ? nullptr : h.hexes[0].data(),
                                                    h.hexes.size(), 8, self);
                             })
      .def_property_readonly("hex_block",
                             [](py::object self) {
                               return readonly_view(self.cast<const MeshData&>().mesh.hex_block,
                                                    self);
                             })
      .def_property_readonly("node_on_surface",
                             [](py::object self) {
                               return readonly_view(
                                   self.cast<const MeshData&>().mesh.node_on_surface, self);
                             })
      .def_property_readonly("warnings", [](const MeshData& d) { return d.warnings; })
      .def_property_readonly("report", [](const MeshData& d) { return to_python(d.report); })
      .def_property_readonly("surface", [](const MeshData& d) { return d.surface; })
      .def_property(
          "heading", [](const MeshData& d) { return d.heading; },
          [](MeshData& d, std::string h) { d.heading = std::move(h); })
      .def("quality", &quality_dict)
      .def("_write", &write_mesh_py, py::arg("path"), py::arg("element_type") = "C3D8")
      .def("write_skin", &write_skin_py, py::arg("path"), py::arg("triangles") = false,
           "Write the mesh's exterior as a surface mesh, as `femesh mesh --skin`: .inp (S4 "
           "shells, S3 with triangles), .stl (triangles) or .vtp.");

  m.def("_mesh", &mesh_surface_py, py::arg("surface"), py::arg("options"), py::arg("method"),
        py::arg("heading"), py::arg("progress"), py::arg("threads"));

  m.def(
      "read_mesh",
      [](const py::object& path) {
        const std::string p = path_string(path);
        HexMesh mesh;
        HexQuality q;
        {
          py::gil_scoped_release release;
          mesh = read_hex_mesh(p);
          q = compute_hex_quality(mesh.nodes, mesh.hexes);
        }
        QualitySummary s = summarize_quality(q);
        return make_mesh_data(std::move(mesh), std::move(q), s, {}, nullptr, "femesh mesh of " + p,
                              nullptr);
      },
      py::arg("path"));
}

}  // namespace femesh::python
