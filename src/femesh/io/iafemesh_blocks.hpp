// IA-FEMesh building-block files: import into and export from a BlockStructure.
//
// The files are legacy VTK unstructured grids of hexahedra (VTK_HEXAHEDRON,
// the corner order of hex_convention.hpp), one cell a block, with optional
// cell data `Mesh_Seed` (3 integers a block). IA-FEMesh's order of the three
// seeds is its own, found from its files (every chain's seeds agree only in
// this order):
//   Mesh_Seed[0] = divisions along v (corner 0 -> 3, femesh axis 1, j),
//   Mesh_Seed[1] = divisions along w (corner 0 -> 4, femesh axis 2, k),
//   Mesh_Seed[2] = divisions along u (corner 0 -> 1, femesh axis 0, i).
//
// Import: points are merged by topology first (cells sharing a point id share
// the vertex) and coincident points within merge_tolerance times the bounding
// box diagonal are merged too (first occurrence kept). Vertex ids follow the
// order of first use by the cells; block ids are the cell indices. Seeds are
// put on every edge of each block axis; without Mesh_Seed every chain gets
// default_divisions. Chains with disagreeing seeds are kept as they are, for
// check_block_structure to report. Errors (InputError naming the file): not a
// legacy unstructured grid, a cell that is not a hexahedron, a non-finite
// point, a Mesh_Seed array of the wrong shape or with a value < 1.
//
// Export: live vertices renumbered 0..n-1 in id order, blocks in id order,
// Mesh_Seed in the order above; written atomically (ASCII legacy VTK).
// Cost: O(P + B) for P points and B blocks.
#pragma once

#include <filesystem>

#include "femesh/blocks/block_structure.hpp"

namespace femesh {

struct IaFemeshImportOptions {
  Index default_divisions = 4;    // for files without Mesh_Seed
  double merge_tolerance = 1e-6;  // relative to the bounding box diagonal; 0 = ids only
};

BlockStructure read_iafemesh_blocks(const std::filesystem::path& path,
                                    const IaFemeshImportOptions& options = {});

void write_iafemesh_blocks(const std::filesystem::path& path, const BlockStructure& s);

// The femesh axis (0 = u, 1 = v, 2 = w) of each Mesh_Seed component.
inline constexpr std::array<int, 3> kMeshSeedAxis = {1, 2, 0};

}  // namespace femesh
