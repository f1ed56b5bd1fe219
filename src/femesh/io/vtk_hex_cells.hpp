// Which VTK cell types femesh reads as hexahedra, and their corner order.
//
// vtk_hex_corner_order(type) is the 8 corners of a cell of that VTK type in
// VTK_HEXAHEDRON order, or null for a cell that is not a hexahedron:
// VTK_HEXAHEDRON and the first 8 nodes of the quadratic hexahedra (types 25,
// 29, 33) as they are, VTK_VOXEL renumbered. Both .vtu readers (VTK's and the
// raw-appended one) use it, so that they read the same cells.
#pragma once

#include <vtkCellType.h>

namespace femesh {

inline const int* vtk_hex_corner_order(int cell_type) {
  static constexpr int kHex[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  static constexpr int kVoxel[8] = {0, 1, 3, 2, 4, 5, 7, 6};
  switch (cell_type) {
    case VTK_HEXAHEDRON:
    case VTK_QUADRATIC_HEXAHEDRON:
    case VTK_TRIQUADRATIC_HEXAHEDRON:
    case VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON:
      return kHex;
    case VTK_VOXEL:
      return kVoxel;
    default:
      return nullptr;
  }
}

}  // namespace femesh
