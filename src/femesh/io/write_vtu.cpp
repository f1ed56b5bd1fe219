// VTK XML unstructured grid output of a hex mesh; see write_vtu.hpp.
#include "femesh/io/write_vtu.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <string>
#include <variant>

#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/core/vtk_messages.hpp"

namespace femesh {
namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be 3 packed doubles");
static_assert(sizeof(Hex) == 8 * sizeof(Index), "Hex must be 8 packed indices");
static_assert(sizeof(Index) == sizeof(int), "Index must be a C int for vtkIntArray");

// VTK arrays that view femesh's storage: VTK only reads them while writing,
// and save = 1 tells VTK not to free them.
template <class Array, class T>
vtkSmartPointer<Array> view_array(const char* name, const T* data, size_t num_tuples,
                                  int num_components) {
  auto a = vtkSmartPointer<Array>::New();
  a->SetName(name);
  a->SetNumberOfComponents(num_components);
  using Value = typename Array::ValueType;
  a->SetArray(const_cast<Value*>(reinterpret_cast<const Value*>(data)),
              static_cast<vtkIdType>(num_tuples) * num_components, /*save=*/1);
  return a;
}

void check_size(const std::string& where, const char* what, size_t size, size_t expected) {
  if (size != expected) {
    throw InputError(where, std::string(what) + " has " + std::to_string(size) +
                                " entries, expected " + std::to_string(expected));
  }
}

void check_mesh(const std::string& where, const HexMesh& mesh, const HexQuality* quality) {
  const size_t num_nodes = mesh.nodes.size(), num_hexes = mesh.hexes.size();
  if (!mesh.node_on_surface.empty()) {
    check_size(where, "node_on_surface", mesh.node_on_surface.size(), num_nodes);
  }
  if (!mesh.hex_block.empty()) check_size(where, "hex_block", mesh.hex_block.size(), num_hexes);
  if (!mesh.hex_ijk.empty()) check_size(where, "hex_ijk", mesh.hex_ijk.size(), num_hexes);
  if (quality != nullptr) {
    for (HexMetric m : kHexMetrics) {
      check_size(where, std::string(metric_name(m)).c_str(), (*quality)[m].size(), num_hexes);
    }
    check_size(where, "min_corner_det", quality->min_corner_det.size(), num_hexes);
    check_size(where, "min_jacobian_bound", quality->min_jacobian_bound.size(), num_hexes);
  }
  for (size_t h = 0; h < num_hexes; ++h) {
    for (Index n : mesh.hexes[h]) {
      if (n < 0 || static_cast<size_t>(n) >= num_nodes) {
        throw InputError(where, "hex " + std::to_string(h) + " refers to node index " +
                                    std::to_string(n) + " outside the " +
                                    std::to_string(num_nodes) + " nodes");
      }
    }
  }
}

size_t array_size(const VtuArray& a) {
  return std::visit([](const auto* v) { return v == nullptr ? size_t{0} : v->size(); }, a.values);
}

void check_extra_arrays(const std::string& where, const std::vector<VtuArray>& arrays,
                        size_t num_tuples, const char* what) {
  for (const VtuArray& a : arrays) {
    if (a.name.empty()) throw InputError(where, std::string("a ") + what + " array has no name");
    if (a.components < 1) {
      throw InputError(where,
                       std::string(what) + " array '" + a.name + "' has fewer than 1 component");
    }
    check_size(where, (std::string(what) + " array '" + a.name + "'").c_str(), array_size(a),
               num_tuples * static_cast<size_t>(a.components));
  }
}

void add_extra_arrays(const std::string& where, vtkDataSetAttributes* data,
                      const std::vector<VtuArray>& arrays, size_t num_tuples) {
  for (const VtuArray& a : arrays) {
    if (data->HasArray(a.name.c_str()) != 0) {
      throw InputError(where, "array '" + a.name + "' is written twice");
    }
    if (const auto* d = std::get_if<const std::vector<double>*>(&a.values)) {
      data->AddArray(
          view_array<vtkDoubleArray>(a.name.c_str(), (*d)->data(), num_tuples, a.components));
    } else {
      const auto* i = std::get<const std::vector<std::int32_t>*>(a.values);
      data->AddArray(
          view_array<vtkTypeInt32Array>(a.name.c_str(), i->data(), num_tuples, a.components));
    }
  }
}

vtkSmartPointer<vtkUnstructuredGrid> make_grid(const HexMesh& mesh, const HexQuality* quality,
                                               vtkTypeInt32Array* offsets) {
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetData(view_array<vtkDoubleArray>("Points", mesh.nodes.data(), mesh.nodes.size(), 3));
  grid->SetPoints(points);

  const size_t num_hexes = mesh.hexes.size();
  auto connectivity =
      view_array<vtkTypeInt32Array>("connectivity", mesh.hexes.data(), 8 * num_hexes, 1);
  offsets->SetNumberOfValues(static_cast<vtkIdType>(num_hexes) + 1);
  for (size_t h = 0; h <= num_hexes; ++h) {
    offsets->SetValue(static_cast<vtkIdType>(h), static_cast<vtkTypeInt32>(8 * h));
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(VTK_HEXAHEDRON, cells);

  if (quality != nullptr) {
    for (HexMetric m : kHexMetrics) {
      const std::string name(metric_name(m));
      grid->GetCellData()->AddArray(
          view_array<vtkDoubleArray>(name.c_str(), (*quality)[m].data(), num_hexes, 1));
    }
    grid->GetCellData()->AddArray(
        view_array<vtkDoubleArray>("min_corner_det", quality->min_corner_det.data(), num_hexes, 1));
    grid->GetCellData()->AddArray(view_array<vtkDoubleArray>(
        "min_jacobian_bound", quality->min_jacobian_bound.data(), num_hexes, 1));
  }
  if (!mesh.hex_block.empty()) {
    grid->GetCellData()->AddArray(
        view_array<vtkIntArray>("block_id", mesh.hex_block.data(), num_hexes, 1));
  }
  if (!mesh.hex_ijk.empty()) {
    grid->GetCellData()->AddArray(
        view_array<vtkIntArray>("block_ijk", mesh.hex_ijk.data(), num_hexes, 3));
  }
  if (!mesh.node_on_surface.empty()) {
    grid->GetPointData()->AddArray(view_array<vtkUnsignedCharArray>(
        "on_surface", mesh.node_on_surface.data(), mesh.nodes.size(), 1));
  }
  return grid;
}

}  // namespace

void write_vtu(const std::filesystem::path& path, const HexMesh& mesh, const HexQuality* quality,
               const VtuWriteOptions& options) {
  const std::string where = path.string();
  check_mesh(where, mesh, quality);
  check_extra_arrays(where, options.cell_arrays, mesh.hexes.size(), "cell");
  check_extra_arrays(where, options.point_arrays, mesh.nodes.size(), "point");
  vtkNew<vtkTypeInt32Array> offsets;  // the one array VTK needs that femesh does not hold
  const vtkSmartPointer<vtkUnstructuredGrid> grid = make_grid(mesh, quality, offsets);
  add_vtu_arrays(where, grid, options);
  write_vtk_grid(path, grid, options);
}

void add_vtu_arrays(const std::string& where, vtkUnstructuredGrid* grid,
                    const VtuWriteOptions& options) {
  const auto num_cells = static_cast<size_t>(grid->GetNumberOfCells());
  const auto num_points = static_cast<size_t>(grid->GetNumberOfPoints());
  check_extra_arrays(where, options.cell_arrays, num_cells, "cell");
  check_extra_arrays(where, options.point_arrays, num_points, "point");
  add_extra_arrays(where, grid->GetCellData(), options.cell_arrays, num_cells);
  add_extra_arrays(where, grid->GetPointData(), options.point_arrays, num_points);
}

void write_vtk_grid(const std::filesystem::path& path, vtkUnstructuredGrid* grid,
                    const VtuWriteOptions& options) {
  const std::string where = path.string();
  write_atomically(path, [&](const std::filesystem::path& temp) {
    const VtkMessages vtk_messages;
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputData(grid);
    writer->SetFileName(temp.c_str());
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetHeaderTypeToUInt64();
    writer->SetIdTypeToInt32();  // femesh indices are 32 bits: halves the connectivity
    switch (options.compression) {
      case VtuCompression::none:
        writer->SetCompressorTypeToNone();
        break;
      case VtuCompression::zlib:
        writer->SetCompressorTypeToZLib();
        writer->SetCompressionLevel(options.compression_level);
        break;
      case VtuCompression::lz4:
        writer->SetCompressorTypeToLZ4();
        writer->SetCompressionLevel(options.compression_level);
        break;
    }
    const int ok = writer->Write();
    if (ok != 1 || writer->GetErrorCode() != vtkErrorCode::NoError || vtk_messages.has_errors()) {
      std::string reason = vtk_messages.first_error();
      if (reason.empty()) {
        reason = vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode());
      }
      throw InputError(where, "VTK could not write the file: " + reason);
    }
  });
}

}  // namespace femesh
