// VTK XML output of an FE model; see write_model_vtu.hpp.
#include "femesh/io/write_model_vtu.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <string>

#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/io/write_vtu.hpp"
#include "femesh/model/check_fe_model.hpp"

namespace femesh {
namespace {

vtkNew<vtkTypeInt32Array> int_array(const char* name, vtkIdType n) {
  vtkNew<vtkTypeInt32Array> a;
  a->SetName(name);
  a->SetNumberOfValues(n);
  return a;
}

vtkNew<vtkUnsignedCharArray> flags(const std::string& name, vtkIdType n,
                                   const std::vector<Index>& on) {
  vtkNew<vtkUnsignedCharArray> a;
  a->SetName(name.c_str());
  a->SetNumberOfValues(n);
  a->FillValue(0);
  for (Index i : on) a->SetValue(i, 1);
  return a;
}

}  // namespace

void write_model_vtu(const std::filesystem::path& path, const FeModel& m,
                     const VtuWriteOptions& options) {
  const std::string where = path.string();
  check_fe_model(m, where);
  for (const ElementSet& s : m.element_sets) {
    if (s.name == "part_id" || s.name == "block_id" || s.name == "material_id") {
      throw InputError(where, "element set '" + s.name + "' has the name of a built-in array");
    }
  }
  const vtkIdType num_elements = m.num_elements(), num_nodes = m.num_nodes();

  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkDoubleArray> coords;
  coords->SetNumberOfComponents(3);
  // VTK only reads the coordinates: view them (save = 1: VTK does not free them).
  coords->SetArray(const_cast<double*>(m.nodes.empty() ? nullptr : m.nodes.front().data()),
                   3 * num_nodes, 1);
  vtkNew<vtkPoints> points;
  points->SetData(coords);
  grid->SetPoints(points);

  size_t total = 0;
  for (const FePart& p : m.parts) total += p.connectivity.size();
  vtkNew<vtkTypeInt32Array> offsets, connectivity;
  offsets->SetNumberOfValues(num_elements + 1);
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(total));
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfValues(num_elements);
  auto part_id = int_array("part_id", num_elements);
  auto block_id = int_array("block_id", num_elements);
  auto material_id = int_array("material_id", num_elements);
  material_id->FillValue(-1);
  vtkIdType c = 0;
  offsets->SetValue(0, 0);
  for (size_t pi = 0; pi < m.parts.size(); ++pi) {
    const FePart& p = m.parts[pi];
    const int k = nodes_per_element(p.element_type);
    std::copy(p.connectivity.begin(), p.connectivity.end(), connectivity->GetPointer(c));
    c += static_cast<vtkIdType>(p.connectivity.size());
    for (Index e = 0; e < p.num_elements; ++e) {
      const vtkIdType id = p.first_element + e;
      offsets->SetValue(id + 1, offsets->GetValue(id) + k);
      types->SetValue(id, k == 20 ? VTK_QUADRATIC_HEXAHEDRON : VTK_HEXAHEDRON);
      part_id->SetValue(id, static_cast<vtkTypeInt32>(pi));
      block_id->SetValue(id, p.element_block.empty() ? -1 : p.element_block[e]);
    }
  }
  for (const SolidSection& s : m.sections) {
    const auto mat = std::find_if(m.materials.begin(), m.materials.end(),
                                  [&](const ElasticMaterial& x) { return x.name == s.material; });
    const auto set = std::find_if(m.element_sets.begin(), m.element_sets.end(),
                                  [&](const ElementSet& x) { return x.name == s.element_set; });
    for (Index e : set->elements) {
      material_id->SetValue(e, static_cast<vtkTypeInt32>(mat - m.materials.begin()));
    }
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(types, cells);
  grid->GetCellData()->AddArray(part_id);
  grid->GetCellData()->AddArray(block_id);
  grid->GetCellData()->AddArray(material_id);
  for (const ElementSet& s : m.element_sets) {
    grid->GetCellData()->AddArray(flags(s.name, num_elements, s.elements));
  }
  for (const NodeSet& s : m.node_sets) {
    grid->GetPointData()->AddArray(flags(s.name, num_nodes, s.nodes));
  }

  add_vtu_arrays(where, grid, options);
  write_vtk_grid(path, grid, options);
}

}  // namespace femesh
