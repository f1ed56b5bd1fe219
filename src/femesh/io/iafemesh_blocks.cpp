// See iafemesh_blocks.hpp.
#include "femesh/io/iafemesh_blocks.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkUnstructuredGridWriter.h>

#include <cmath>
#include <unordered_map>

#include "femesh/blocks/edge_chains.hpp"
#include "femesh/core/atomic_write.hpp"
#include "femesh/core/check_legacy_vtk.hpp"
#include "femesh/core/error.hpp"

namespace femesh {
namespace {

// VTK prints its warnings; the library must not. Restores the setting at the end.
class QuietVtk {
 public:
  QuietVtk() : previous_(vtkObject::GetGlobalWarningDisplay()) {
    vtkObject::GlobalWarningDisplayOff();
  }
  ~QuietVtk() { vtkObject::SetGlobalWarningDisplay(previous_); }
  QuietVtk(const QuietVtk&) = delete;
  QuietVtk& operator=(const QuietVtk&) = delete;

 private:
  int previous_;
};

// Maps each point to the first earlier point within tol (grid hash of cell tol).
std::vector<Index> merge_points(const std::vector<Vec3>& points, double tol) {
  std::vector<Index> rep(points.size());
  if (!(tol > 0)) {
    for (size_t i = 0; i < points.size(); ++i) rep[i] = static_cast<Index>(i);
    return rep;
  }
  auto cell = [tol](const Vec3& p) {
    return (p / tol).array().floor().cast<std::int64_t>().eval();
  };
  auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    return (x * 73856093) ^ (y * 19349663) ^ (z * 83492791);
  };
  std::unordered_map<std::int64_t, std::vector<Index>> grid;
  for (size_t i = 0; i < points.size(); ++i) {
    const auto c = cell(points[i]);
    Index found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx) {
      for (int dy = -1; dy <= 1 && found < 0; ++dy) {
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto it = grid.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == grid.end()) continue;
          for (const Index j : it->second) {
            if ((points[static_cast<size_t>(j)] - points[i]).norm() <= tol) {
              found = j;
              break;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = static_cast<Index>(i);
      grid[key(c[0], c[1], c[2])].push_back(found);
    }
    rep[i] = found;
  }
  return rep;
}

}  // namespace

BlockStructure read_iafemesh_blocks(const std::filesystem::path& path,
                                    const IaFemeshImportOptions& options) {
  const std::string where = path.string();
  if (!std::filesystem::exists(path)) throw InputError(where, "no such file");
  check_legacy_vtk_file(where);  // every declared size against the bytes present
  const QuietVtk quiet;
  vtkNew<vtkUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  if (reader->IsFileUnstructuredGrid() == 0) {
    throw InputError(where, "not a legacy VTK unstructured grid file");
  }
  reader->Update();
  if (reader->GetErrorCode() != 0) throw InputError(where, "VTK could not read the file");
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (grid == nullptr) throw InputError(where, "VTK read no unstructured grid");

  const vtkIdType num_points = grid->GetNumberOfPoints();
  std::vector<Vec3> points(static_cast<size_t>(num_points));
  Bounds bounds;
  for (vtkIdType i = 0; i < num_points; ++i) {
    double p[3];
    grid->GetPoint(i, p);
    points[static_cast<size_t>(i)] = Vec3(p[0], p[1], p[2]);
    if (!points[static_cast<size_t>(i)].allFinite()) {
      throw InputError(where, "point " + std::to_string(i) + " has a non-finite coordinate");
    }
    bounds.add(points[static_cast<size_t>(i)]);
  }
  const std::vector<Index> rep = merge_points(points, options.merge_tolerance * bounds.diagonal());

  const vtkIdType num_cells = grid->GetNumberOfCells();
  vtkDataArray* seeds = grid->GetCellData()->GetArray("Mesh_Seed");
  if (seeds != nullptr &&
      (seeds->GetNumberOfComponents() != 3 || seeds->GetNumberOfTuples() != num_cells)) {
    throw InputError(where, "Mesh_Seed must hold 3 values for each of the " +
                                std::to_string(num_cells) + " cells");
  }
  BlockStructure s;
  std::vector<VertexId> vertex_of_point(static_cast<size_t>(num_points), VertexId{});
  for (vtkIdType c = 0; c < num_cells; ++c) {
    if (grid->GetCellType(c) != VTK_HEXAHEDRON) {
      throw InputError(where, "cell " + std::to_string(c) + " has VTK type " +
                                  std::to_string(grid->GetCellType(c)) +
                                  "; building blocks are hexahedra (type 12)");
    }
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    grid->GetCellPoints(c, npts, pts);
    Block b;
    for (size_t k = 0; k < 8; ++k) {
      const auto p = static_cast<size_t>(rep[static_cast<size_t>(pts[k])]);
      if (vertex_of_point[p].value < 0) vertex_of_point[p] = s.add_vertex(Vertex{points[p], false});
      b.vertices[k] = vertex_of_point[p];
    }
    const BlockId id = s.add_block(b);
    if (seeds == nullptr) continue;
    for (int k = 0; k < 3; ++k) {
      const double value = seeds->GetComponent(c, k);
      if (!(value >= 1 && value <= 1e6) || value != std::floor(value)) {
        throw InputError(where, "cell " + std::to_string(c) + " has Mesh_Seed " +
                                    std::to_string(value) + "; seeds are integers >= 1");
      }
      const int axis = kMeshSeedAxis[static_cast<size_t>(k)];
      for (int e = 4 * axis; e < 4 * axis + 4; ++e) {
        s.seeds.emplace(block_edge(s.block(id), e), EdgeSeed{static_cast<Index>(value), 1.0});
      }
    }
  }
  fill_chain_seeds(s, options.default_divisions);
  return s;
}

void write_iafemesh_blocks(const std::filesystem::path& path, const BlockStructure& s) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::vector<vtkIdType> point_of_vertex(s.vertices.size(), -1);
  for (const VertexId v : s.vertex_ids()) {
    const Vec3& p = s.vertex(v).position;
    point_of_vertex[static_cast<size_t>(v.value)] = points->InsertNextPoint(p.x(), p.y(), p.z());
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  vtkNew<vtkIntArray> seeds;
  seeds->SetName("Mesh_Seed");
  seeds->SetNumberOfComponents(3);
  for (const BlockId id : s.block_ids()) {
    const Block& b = s.block(id);
    vtkIdType ids[8];
    for (size_t k = 0; k < 8; ++k) {
      (void)s.vertex(b.vertices[k]);  // throws on an unknown vertex
      ids[k] = point_of_vertex[static_cast<size_t>(b.vertices[k].value)];
    }
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
    const Divisions d = block_seeds(s, id).divisions;
    int tuple[3];
    for (size_t k = 0; k < 3; ++k) tuple[k] = d[static_cast<size_t>(kMeshSeedAxis[k])];
    seeds->InsertNextTypedTuple(tuple);
  }
  grid->GetCellData()->AddArray(seeds);
  write_atomically(path, [&](const std::filesystem::path& temp) {
    const QuietVtk quiet;
    vtkNew<vtkUnstructuredGridWriter> writer;
    writer->SetFileName(temp.c_str());
    writer->SetInputData(grid);
    writer->SetFileTypeToASCII();
    if (writer->Write() == 0 || writer->GetErrorCode() != 0) {
      throw InputError(path.string(), "VTK could not write the file");
    }
  });
}

}  // namespace femesh
