// Repair of a set of grid cells so that its boundary is a 2-manifold and no
// part of it is one cell thick, before it becomes a hex mesh.
//
// A voxel set's boundary fails to be a manifold in two ways (Latecki's
// critical configurations): two cells that share only an edge, with the two
// other cells around that edge empty; and the cells around a grid vertex
// falling apart into pieces that touch only there (or the empty cells doing
// so, a pinched cavity). Both are found on the 2 x 2 x 2 cells around every
// grid vertex: the kept cells there, and the empty ones, must each be
// face-connected. A one-cell neck, a kept cell whose two neighbours along an
// axis are both empty, has a hex with two opposite faces on the boundary,
// which the boundary layer and projection cannot make valid.
//
// Every defect is mended by adding a cell: among the empty candidates, the one
// whose centre lies nearest the surface (`closeness`, smaller is nearer), so
// the set grows where the shape is, not away from it. Adding never creates a
// defect that cannot be mended by adding more, so the passes end (at worst
// the whole grid); they stop after max_passes with what is left counted.
// Cost: O(#cells) per pass; a few passes in practice.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "femesh/core/types.hpp"

namespace femesh {

struct VoxelRepairReport {
  Index added = 0;           // cells added in all
  Index edge_defects = 0;    // of which for cells sharing only an edge
  Index vertex_defects = 0;  // ... cells or gaps meeting only at a vertex
  Index thin_defects = 0;    // ... one-cell necks
  int passes = 0;
  Index left = 0;  // defects still there after max_passes (0: the boundary is a 2-manifold)
};

// keep: per cell, i + I (j + J k). closeness(cell): smaller for cells nearer
// the shape. Cells on the grid's outer layer are never added.
VoxelRepairReport make_voxels_manifold(const std::array<Index, 3>& cells,
                                       std::vector<std::uint8_t>& keep,
                                       const std::function<double(std::int64_t)>& closeness,
                                       int max_passes = 50);

// Defects of the kind above that a set has (0: a manifold boundary, no necks).
Index count_voxel_defects(const std::array<Index, 3>& cells, const std::vector<std::uint8_t>& keep);

}  // namespace femesh
