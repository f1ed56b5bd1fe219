// Checking a legacy .vtk file's declared sizes before VTK's reader sees it.
//
// VTK's legacy readers allocate what a header declares ("POINTS 1000000000
// float" in a 176-byte file grows past 11 GB) and trust cell connectivity.
// check_legacy_vtk walks the whole file first, section by section, as the
// reader would, and throws InputError(where, reason) naming the section for
// anything the bytes present cannot back: a count the rest of the file cannot
// hold (each binary value takes its size, each ASCII value two bytes at
// least), a CELLS/POLYGONS list whose cell sizes do not add up to its
// declared size, a point id outside the points, an offset that is not
// increasing, an unknown keyword or data type. Then no allocation VTK makes
// exceeds a small multiple of the file size.
//
// Reads: ASCII and BINARY, versions 2 to 5.1 (OFFSETS/CONNECTIVITY), DATASET
// POLYDATA and UNSTRUCTURED_GRID, FIELD, POINT_DATA and CELL_DATA attributes
// (SCALARS, COLOR_SCALARS, LOOKUP_TABLE, VECTORS, NORMALS, TEXTURE_COORDINATES,
// TENSORS, GLOBAL_IDS, PEDIGREE_IDS) and METADATA blocks. Linear in the size.
#pragma once

#include <string>
#include <string_view>

namespace femesh {

struct LegacyVtkShape {
  std::string dataset;  // "POLYDATA" or "UNSTRUCTURED_GRID"
  bool binary = false;
  long long num_points = 0;
  long long num_cells = 0;  // polydata: all its cell lists together
};

// `content` is the whole file; `where` names it in errors.
LegacyVtkShape check_legacy_vtk(const std::string& where, std::string_view content);

// Reads the file at `path` and checks it.
LegacyVtkShape check_legacy_vtk_file(const std::string& path);

}  // namespace femesh
