// femesh.HexMesh, femesh.mesh (the CLI's `femesh mesh`), femesh.read_mesh.
#include <pybind11/stl.h>

#include <filesystem>
#include <optional>

#include "bindings.hpp"
#include "call_context.hpp"
#include "femesh/core/error.hpp"
#include "femesh/io/read_hex_mesh.hpp"
#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/mesh/result_json.hpp"
#include "femesh/project/meshing_keywords.hpp"
#include "femesh/project/project_json.hpp"
#include "femesh/surface/closest_point_index.hpp"
#include "json_bridge.hpp"
#include "mesh_outputs.hpp"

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

BlockAlignment alignment_from_name(const std::string& name) {
  for (BlockAlignment a :
       {BlockAlignment::tighter, BlockAlignment::axes, BlockAlignment::principal}) {
    if (name == alignment_name(a)) return a;
  }
  throw InputError("alignment",
                   "unknown alignment \"" + name + "\"; valid: tighter, axes, principal");
}

int axis_from_name(const std::string& name, const std::string& where) {
  if (name == "u" || name == "0") return 0;
  if (name == "v" || name == "1") return 1;
  if (name == "w" || name == "2") return 2;
  throw InputError(where, "unknown axis \"" + name + "\"; valid: u, v, w");
}

// femesh.mesh's compiled half: the surface is already read (__init__.py).
MeshPtr mesh_surface_py(std::shared_ptr<SurfaceData> surface, py::object element_size,
                        py::object divisions, const std::string& method, const py::dict& options,
                        const std::string& alignment, double padding,
                        std::optional<std::int64_t> max_elements, std::optional<double> ogrid_core,
                        const std::string& ogrid_axis, const std::string& heading,
                        py::object progress, py::object threads) {
  MeshSurfaceOptions o;
  o.block = {.alignment = alignment_from_name(alignment), .padding = padding};
  if (max_elements) o.seeds.max_hexes = *max_elements;
  if (!element_size.is_none() && !divisions.is_none()) {
    throw InputError("element_size", "give element_size or divisions, not both");
  }
  if (!element_size.is_none()) o.seeds.element_size = element_size.cast<double>();
  if (!divisions.is_none()) {
    // "N" or "I,J,K", read by the parser of the CLI's --divisions.
    std::string text;
    if (py::isinstance<py::int_>(divisions)) {
      text = std::to_string(divisions.cast<std::int64_t>());
    } else {
      for (const auto& d : divisions) {
        if (!text.empty()) text += ",";
        text += std::to_string(d.cast<std::int64_t>());
      }
    }
    o.seeds.divisions = parse_divisions(text);
  }
  o.meshing = meshing_options_from_keywords(to_json_value(options, "options"));
  if (method != "auto" && method != "block" && method != "ogrid") {
    throw InputError("method", "unknown method \"" + method + "\"; valid: auto, block, ogrid");
  }
  if (method == "ogrid") {
    OGrid g;
    if (ogrid_core) g.core = *ogrid_core;
    if (!ogrid_axis.empty()) g.axis = axis_from_name(ogrid_axis, "ogrid_axis");
    o.ogrid = g;
  } else if (ogrid_core || !ogrid_axis.empty()) {
    throw InputError(ogrid_core ? "ogrid_core" : "ogrid_axis", "needs method=\"ogrid\"");
  }
  CallContext call(std::move(progress), std::move(threads));
  MeshSurfaceResult r = call.run([&] { return mesh_surface(surface->surface, o, call.log()); });
  nlohmann::json report = result_json(r);
  report["command"] = "mesh";
  report["phases"] = phases_json(call.log());
  return make_mesh_data(std::move(r.mesh), std::move(r.quality), r.summary, std::move(r.warnings),
                        std::move(report), heading, std::move(surface));
}

void write_mesh_py(const MeshData& m, const py::object& path, const std::string& element_type,
                   const std::vector<std::string>& skins, bool skin_triangles) {
  const std::string out = path_string(path);
  const std::optional<ElementType> type = element_type_from_name(element_type);
  if (!type) {
    throw InputError("element_type", "unknown type \"" + element_type +
                                         "\"; valid: C3D8, C3D8R, C3D8I, C3D20, C3D20R");
  }
  cli::check_mesh_outputs({out}, skins);
  py::gil_scoped_release release;
  // Quadratic elements put their boundary mid-edge nodes on the surface.
  std::optional<ClosestPointIndex> index;
  std::optional<SurfaceConstraint> constraint;
  if (nodes_per_element(*type) == 20) {
    if (!m.surface) {
      throw InputError(element_type, "needs the surface the mesh was made from (mesh() gives it)");
    }
    index.emplace(m.surface->surface);
    constraint.emplace(SurfaceConstraint{m.surface->surface, *index});
  }
  cli::write_mesh_outputs({out}, m.mesh, m.quality,
                          {.heading = m.heading,
                           .element_type = *type,
                           .surface = constraint ? &*constraint : nullptr,
                           .skins = skins,
                           .skin_triangles = skin_triangles});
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
      .def("_write", &write_mesh_py, py::arg("path"), py::arg("element_type") = "C3D8",
           py::arg("skins") = std::vector<std::string>{}, py::arg("skin_triangles") = false);

  m.def("_mesh", &mesh_surface_py, py::arg("surface"), py::arg("element_size"),
        py::arg("divisions"), py::arg("method"), py::arg("options"), py::arg("alignment"),
        py::arg("padding"), py::arg("max_elements"), py::arg("ogrid_core"), py::arg("ogrid_axis"),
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
