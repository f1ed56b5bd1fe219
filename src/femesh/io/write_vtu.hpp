// Writing a hex mesh as a VTK XML unstructured grid (.vtu), atomically.
//
// The file is binary, appended raw (not base64), zlib level 1 by default,
// 64-bit headers, 32-bit connectivity; ParaView, VTK and meshio read it. It holds
//   points                 #N float64
//   cells                  #H VTK_HEXAHEDRON
//   cell data              every quality metric of kHexMetrics by metric_name
//                          (float64), "min_corner_det" and "min_jacobian_bound"
//                          (the smallest Bernstein coefficient of det J: > 0
//                          proves the element valid), when `quality` is given;
//                          "block_id" (int32) and "block_ijk" (3 x int32) when
//                          mesh.hex_block / mesh.hex_ijk are not empty
//   point data             "on_surface" (uint8) when mesh.node_on_surface is not empty
//   extra arrays           options.cell_arrays / options.point_arrays: any named
//                          per-cell or per-node data (sets as 0/1 flags, material
//                          ids, CT density and modulus), float64 or int32
// read_hex_mesh reads block_id, block_ijk and on_surface back.
//
// Compression, measured on 10^6 hexes with quality (bench/io_quality_bench.cpp;
// 22 quality arrays since every Verdict metric is written, 8 MB each raw):
//   zlib level 1  199 MB in 6.5 s   (smallest; meshio reads it as is)
//   none          255 MB in 0.31 s  (the default)
//   LZ4 level 1   238 MB in 0.51 s  (meshio needs the python lz4 module)
// With the 6 metrics of earlier versions: 87 MB / 2.3 s, 135 MB / 0.19 s,
// 118 MB / 0.22 s. Choose none where write time matters more than size.
//
// Input: mesh (arrays of #N / #H entries or empty), quality (arrays of #H) or
// null. Throws InputError naming `path` for mismatched sizes or when VTK fails
// to write (its message is kept); no file is left behind then. VTK's messages
// are caught, never printed.
// Cost: O(#N + #H); the arrays are handed to VTK without copies.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/quality/hex_quality.hpp"

class vtkUnstructuredGrid;

namespace femesh {

enum class VtuCompression { none, zlib, lz4 };

// A named array with one tuple of `components` values per cell (or per node).
// The writer views the values without copying: they must outlive the call.
struct VtuArray {
  std::string name;
  int components = 1;
  std::variant<const std::vector<double>*, const std::vector<std::int32_t>*> values;
};

struct VtuWriteOptions {
  // None by default: measured on 10^6 hexes, raw binary writes in 0.31 s
  // (255 MB) where zlib level 1 takes 6.5 s (199 MB); LZ4 (0.51 s, 238 MB)
  // needs the python lz4 module for meshio to read it.
  VtuCompression compression = VtuCompression::none;
  int compression_level = 1;  // 1 (fast) .. 9 (small), for zlib and lz4
  // Extra data: each array has components * #H (or * #N) values; a name that
  // repeats a built-in array's is an error.
  std::vector<VtuArray> cell_arrays;
  std::vector<VtuArray> point_arrays;
};

// Writes any VTK unstructured grid to `path` as write_vtu does (appended raw
// binary, 64-bit headers, 32-bit ids, options.compression), atomically;
// throws InputError naming `path` with VTK's message if VTK fails. Shared by
// every .vtu writer (io/write_model_vtu.hpp).
void write_vtk_grid(const std::filesystem::path& path, vtkUnstructuredGrid* grid,
                    const VtuWriteOptions& options = {});

// Adds options' extra cell and point arrays to `grid` (sizes checked against
// its cells and points; a name already present is an error naming `where`).
void add_vtu_arrays(const std::string& where, vtkUnstructuredGrid* grid,
                    const VtuWriteOptions& options);

void write_vtu(const std::filesystem::path& path, const HexMesh& mesh,
               const HexQuality* quality = nullptr, const VtuWriteOptions& options = {});

}  // namespace femesh
