// Exterior surface meshes of a part; see write_surface_mesh.hpp.
#include "femesh/io/write_surface_mesh.hpp"

#include <vtkCellArray.h>
#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>

#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/core/vtk_messages.hpp"
#include "femesh/io/inp_lines.hpp"
#include "femesh/io/text_chunks.hpp"
#include "femesh/io/write_surface_stl.hpp"
#include "femesh/model/add_part.hpp"
#include "femesh/model/check_fe_model.hpp"
#include "femesh/core/element_faces.hpp"

namespace femesh {
namespace {

void write_inp_shells(const std::filesystem::path& path, const FeModel& m, Index part,
                      const PartExterior& s, SurfaceElementShape shape) {
  TextChunks out;
  const bool quads = shape == SurfaceElementShape::quads;
  out.push_back("*HEADING\nfemesh exterior surface of part " + m.parts[part].name + ": " +
                std::to_string(s.points.size()) + " nodes, " +
                std::to_string(quads ? s.quads.size() : s.triangles.size()) +
                (quads ? " S4 shells" : " S3 shells") + "\n*NODE\n");
  append_inp_node_lines(out, s.points, 1);
  out.push_back(std::string("*ELEMENT, TYPE=") + (quads ? "S4" : "S3") +
                ", ELSET=" + m.parts[part].name + "_shell\n");
  if (quads) {
    append_inp_element_lines(
        out,
        std::span<const Index>(s.quads.empty() ? nullptr : s.quads.front().data(),
                               4 * s.quads.size()),
        4, 1, 1);
  } else {
    append_inp_element_lines(
        out,
        std::span<const Index>(s.triangles.empty() ? nullptr : s.triangles.front().data(),
                               3 * s.triangles.size()),
        3, 1, 1);
  }
  write_text_chunks(path, out);
}

void write_vtp(const std::filesystem::path& path, const PartExterior& s) {
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(s.points.size()));
  for (size_t i = 0; i < s.points.size(); ++i) {
    points->SetPoint(static_cast<vtkIdType>(i), s.points[i].data());
  }
  poly->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  for (const auto& q : s.quads) {
    const vtkIdType ids[4] = {q[0], q[1], q[2], q[3]};
    polys->InsertNextCell(4, ids);
  }
  for (const auto& t : s.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  poly->SetPolys(polys);
  write_atomically(path, [&](const std::filesystem::path& temp) {
    const VtkMessages vtk_messages;
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(poly);
    writer->SetFileName(temp.c_str());
    writer->SetDataModeToBinary();
    if (writer->Write() != 1 || writer->GetErrorCode() != vtkErrorCode::NoError ||
        vtk_messages.has_errors()) {
      throw InputError(path.string(),
                       "VTK could not write the file: " + vtk_messages.first_error());
    }
  });
}

}  // namespace

PartExterior part_exterior(const FeModel& m, Index part, SurfaceElementShape shape) {
  const FePart& p = m.parts.at(part);
  const FeSurface boundary = part_boundary_surface(m, part, "exterior");
  const int k = nodes_per_element(p.element_type);
  PartExterior s;
  std::vector<Index> point_of(p.num_nodes, -1);
  std::vector<std::array<Index, 4>> quads;
  for (const ElementFace& f : boundary.faces) {
    const Index* c = p.connectivity.data() + static_cast<size_t>(f.element - p.first_element) * k;
    std::array<Index, 4> q;
    for (int i = 0; i < 4; ++i) {
      q[i] = c[kFaceCorners[f.face][i]];
      point_of[q[i] - p.first_node] = 0;
    }
    quads.push_back(q);
  }
  for (Index n = 0; n < p.num_nodes; ++n) {
    if (point_of[n] < 0) continue;
    point_of[n] = static_cast<Index>(s.points.size());
    s.points.push_back(m.nodes[p.first_node + n]);
    s.point_node.push_back(p.first_node + n);
  }
  for (std::array<Index, 4>& q : quads) {
    for (Index& i : q) i = point_of[i - p.first_node];
    if (shape == SurfaceElementShape::quads) {
      s.quads.push_back(q);
      continue;
    }
    const double ac = (s.points[q[2]] - s.points[q[0]]).squaredNorm();
    const double bd = (s.points[q[3]] - s.points[q[1]]).squaredNorm();
    if (ac <= bd) {
      s.triangles.push_back({q[0], q[1], q[2]});
      s.triangles.push_back({q[0], q[2], q[3]});
    } else {
      s.triangles.push_back({q[0], q[1], q[3]});
      s.triangles.push_back({q[1], q[2], q[3]});
    }
  }
  return s;
}

void write_surface_mesh(const std::filesystem::path& path, const FeModel& m, Index part,
                        SurfaceElementShape shape) {
  const std::string where = path.string();
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext != ".inp" && ext != ".stl" && ext != ".vtp") {
    throw InputError(where,
                     "unknown surface mesh extension '" + ext + "' (choose from .inp, .stl, .vtp)");
  }
  check_fe_model(m, where);
  if (part < 0 || part >= static_cast<Index>(m.parts.size())) {
    throw InputError(where, "part " + std::to_string(part) + " is not in the model");
  }
  if (ext == ".stl") {
    const PartExterior s = part_exterior(m, part, SurfaceElementShape::triangles);
    TriangleSurface t;
    t.points = s.points;
    t.triangles.assign(s.triangles.begin(), s.triangles.end());
    write_surface_stl(path, t);
    return;
  }
  const PartExterior s = part_exterior(m, part, shape);
  if (ext == ".inp") {
    write_inp_shells(path, m, part, s, shape);
  } else {
    write_vtp(path, s);
  }
}

}  // namespace femesh
