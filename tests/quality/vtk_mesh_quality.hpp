// VTK's vtkMeshQuality on a femesh mesh, one metric at a time (as that filter
// works): the peer the tests and bench/quality_metrics_bench.cpp compare with.
//
// vtk_hex_grid(nodes, hexes) builds the unstructured grid once (a copy);
// vtk_mesh_quality(grid, m) runs the filter for metric m and returns its
// "Quality" cell array (#H). For the size metrics the filter first computes
// the mean hex volume itself and sets Verdict's global hex size. Header-only;
// link VTK::FiltersVerdict and VTK::CommonDataModel.
#pragma once

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <stdexcept>
#include <vector>

#include "femesh/core/types.hpp"
#include "femesh/quality/hex_metric.hpp"

namespace femesh::test {

// vtkMeshQuality's measure (VTK_QUALITY_*) of metric m.
inline int vtk_quality_measure(HexMetric m) {
  switch (m) {
    case HexMetric::volume:
      return VTK_QUALITY_VOLUME;
    case HexMetric::jacobian:
      return VTK_QUALITY_JACOBIAN;
    case HexMetric::scaled_jacobian:
      return VTK_QUALITY_SCALED_JACOBIAN;
    case HexMetric::edge_ratio:
      return VTK_QUALITY_EDGE_RATIO;
    case HexMetric::max_aspect_frobenius:
      return VTK_QUALITY_MAX_ASPECT_FROBENIUS;
    case HexMetric::mean_aspect_frobenius:
      return VTK_QUALITY_MED_ASPECT_FROBENIUS;
    case HexMetric::max_edge_ratio:
      return VTK_QUALITY_MAX_EDGE_RATIO;
    case HexMetric::condition:
      return VTK_QUALITY_CONDITION;
    case HexMetric::shape:
      return VTK_QUALITY_SHAPE;
    case HexMetric::relative_size_squared:
      return VTK_QUALITY_RELATIVE_SIZE_SQUARED;
    case HexMetric::shape_and_size:
      return VTK_QUALITY_SHAPE_AND_SIZE;
    case HexMetric::shear:
      return VTK_QUALITY_SHEAR;
    case HexMetric::shear_and_size:
      return VTK_QUALITY_SHEAR_AND_SIZE;
    case HexMetric::skew:
      return VTK_QUALITY_SKEW;
    case HexMetric::taper:
      return VTK_QUALITY_TAPER;
    case HexMetric::stretch:
      return VTK_QUALITY_STRETCH;
    case HexMetric::diagonal:
      return VTK_QUALITY_DIAGONAL;
    case HexMetric::dimension:
      return VTK_QUALITY_DIMENSION;
    case HexMetric::oddy:
      return VTK_QUALITY_ODDY;
    case HexMetric::distortion:
      return VTK_QUALITY_DISTORTION;
  }
  throw std::logic_error("unknown metric");
}

inline vtkSmartPointer<vtkUnstructuredGrid> vtk_hex_grid(const std::vector<Vec3>& nodes,
                                                         const std::vector<Hex>& hexes) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(nodes.size()));
  for (size_t n = 0; n < nodes.size(); ++n) {
    points->SetPoint(static_cast<vtkIdType>(n), nodes[n].data());
  }
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(hexes.size()),
                       8 * static_cast<vtkIdType>(hexes.size()));
  for (const Hex& h : hexes) {
    const vtkIdType ids[8] = {h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7]};
    cells->InsertNextCell(8, ids);
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->SetCells(VTK_HEXAHEDRON, cells);
  return grid;
}

inline std::vector<double> vtk_mesh_quality(vtkUnstructuredGrid* grid, HexMetric m) {
  vtkNew<vtkMeshQuality> filter;
  filter->SetInputData(grid);
  filter->SetHexQualityMeasure(vtk_quality_measure(m));
  filter->SaveCellQualityOn();
  filter->Update();
  vtkDataArray* quality =
      vtkDataSet::SafeDownCast(filter->GetOutput())->GetCellData()->GetArray("Quality");
  if (quality == nullptr) throw std::runtime_error("vtkMeshQuality gave no Quality array");
  std::vector<double> out(static_cast<size_t>(quality->GetNumberOfTuples()));
  for (size_t h = 0; h < out.size(); ++h)
    out[h] = quality->GetComponent(static_cast<vtkIdType>(h), 0);
  return out;
}

}  // namespace femesh::test
