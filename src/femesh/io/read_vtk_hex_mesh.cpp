// VTK unstructured grids to HexMesh; see read_vtk_hex_mesh.hpp.
#include "femesh/io/read_vtk_hex_mesh.hpp"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <string>

#include "femesh/core/check_legacy_vtk.hpp"
#include "femesh/core/error.hpp"
#include "femesh/core/vtk_messages.hpp"
#include "femesh/io/read_vtu_appended.hpp"
#include "femesh/io/vtk_hex_cells.hpp"

namespace femesh {
namespace {

// A warning that says "error" means the data was not read as declared: VtkMessages
// counts it as an error.
void throw_if_failed(const std::string& where, const VtkMessages& vtk_messages,
                     vtkAlgorithm* reader) {
  if (vtk_messages.has_errors() || reader->GetErrorCode() != 0) {
    std::string reason = vtk_messages.first_error();
    if (reason.empty()) reason = vtk_messages.first_warning();
    if (reason.empty()) reason = vtkErrorCode::GetStringFromErrorCode(reader->GetErrorCode());
    throw InputError(where, "VTK could not read the file: " + reason);
  }
}

vtkSmartPointer<vtkUnstructuredGrid> read_grid(const std::filesystem::path& path,
                                               VtkFileKind kind) {
  const std::string where = path.string();
  const VtkMessages vtk_messages;
  if (kind == VtkFileKind::xml) {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    if (reader->CanReadFile(path.c_str()) == 0) {
      throw InputError(where, "not a VTK XML unstructured grid file");
    }
    reader->SetFileName(path.c_str());
    reader->Update();
    throw_if_failed(where, vtk_messages, reader);
    return reader->GetOutput();
  }
  check_legacy_vtk_file(where);  // every declared size against the bytes present
  vtkNew<vtkUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  if (reader->IsFileUnstructuredGrid() == 0) {
    throw_if_failed(where, vtk_messages, reader);
    throw InputError(where, "not a legacy VTK unstructured grid file");
  }
  reader->Update();
  throw_if_failed(where, vtk_messages, reader);
  return reader->GetOutput();
}

}  // namespace

HexMeshReadResult read_vtk_hex_mesh(const std::filesystem::path& path, VtkFileKind kind) {
  const std::string where = path.string();
  if (kind == VtkFileKind::xml) {
    // femesh's own layout without VTK's per-cell objects; any other to VTK.
    if (std::optional<HexMeshReadResult> fast = read_vtu_appended(path)) return std::move(*fast);
  }
  const vtkSmartPointer<vtkUnstructuredGrid> grid = read_grid(path, kind);
  if (grid == nullptr) throw InputError(where, "VTK read no unstructured grid");

  HexMeshReadResult r;
  HexMesh& mesh = r.mesh;
  const vtkIdType num_points = grid->GetNumberOfPoints();
  mesh.nodes.resize(static_cast<size_t>(num_points));
  if (num_points > 0) {
    vtkDataArray* coords = grid->GetPoints()->GetData();
    if (auto* d = vtkDoubleArray::SafeDownCast(coords);
        d != nullptr && d->GetNumberOfComponents() == 3) {
      std::memcpy(static_cast<void*>(mesh.nodes.data()), d->GetPointer(0),
                  sizeof(Vec3) * mesh.nodes.size());
    } else {
      for (vtkIdType i = 0; i < num_points; ++i) {
        double p[3];
        coords->GetTuple(i, p);
        mesh.nodes[static_cast<size_t>(i)] = Vec3(p[0], p[1], p[2]);
      }
    }
  }
  for (size_t i = 0; i < mesh.nodes.size(); ++i) {
    if (!mesh.nodes[i].allFinite()) {
      throw InputError(where, "point " + std::to_string(i) + " has a non-finite coordinate");
    }
  }

  // Hexahedra, and which cell of the file each one is (for the cell data).
  const vtkIdType num_cells = grid->GetNumberOfCells();
  std::vector<vtkIdType> hex_cell;
  mesh.hexes.reserve(static_cast<size_t>(num_cells));
  hex_cell.reserve(static_cast<size_t>(num_cells));
  for (vtkIdType c = 0; c < num_cells; ++c) {
    const int* order = vtk_hex_corner_order(grid->GetCellType(c));
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    if (order != nullptr) grid->GetCellPoints(c, npts, pts);
    if (order == nullptr || npts < 8) {
      ++r.num_skipped_cells;
      continue;
    }
    Hex h;
    for (size_t k = 0; k < 8; ++k) {
      const vtkIdType p = pts[order[k]];
      if (p < 0 || p >= num_points) {
        throw InputError(where, "cell " + std::to_string(c) + " refers to point " +
                                    std::to_string(p) + " outside the " +
                                    std::to_string(num_points) + " points");
      }
      h[k] = static_cast<Index>(p);
    }
    mesh.hexes.push_back(h);
    hex_cell.push_back(c);
  }

  if (vtkDataArray* a = grid->GetPointData()->GetArray("on_surface");
      a != nullptr && a->GetNumberOfTuples() == num_points) {
    mesh.node_on_surface.resize(static_cast<size_t>(num_points));
    for (vtkIdType i = 0; i < num_points; ++i) {
      mesh.node_on_surface[static_cast<size_t>(i)] = a->GetComponent(i, 0) != 0.0 ? 1 : 0;
    }
  }
  if (vtkDataArray* a = grid->GetCellData()->GetArray("block_id");
      a != nullptr && a->GetNumberOfTuples() == num_cells) {
    mesh.hex_block.resize(hex_cell.size());
    for (size_t h = 0; h < hex_cell.size(); ++h) {
      mesh.hex_block[h] = static_cast<Index>(std::llround(a->GetComponent(hex_cell[h], 0)));
    }
  }
  if (vtkDataArray* a = grid->GetCellData()->GetArray("block_ijk");
      a != nullptr && a->GetNumberOfTuples() == num_cells && a->GetNumberOfComponents() == 3) {
    mesh.hex_ijk.resize(hex_cell.size());
    for (size_t h = 0; h < hex_cell.size(); ++h) {
      for (int k = 0; k < 3; ++k) {
        mesh.hex_ijk[h][static_cast<size_t>(k)] =
            static_cast<Index>(std::llround(a->GetComponent(hex_cell[h], k)));
      }
    }
  }
  return r;
}

}  // namespace femesh
