// The kept cells of an overlay grid as a hex mesh: one hex per cell, one node
// per grid node used, numbered in grid order; positively oriented (the grid's
// frame is right-handed). hex_block is 0 and hex_ijk the cell's (i, j, k).
// node_on_surface marks the nodes on the boundary of the set. Cost: O(#cells).
#pragma once

#include <cstdint>
#include <vector>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/mesh/overlay_grid.hpp"

namespace femesh {

HexMesh voxel_hex_mesh(const OverlayGrid& grid, const std::vector<std::uint8_t>& keep);

// The boundary faces of a hex mesh as quads wound outwards (kFaceCorners).
std::vector<std::array<Index, 4>> boundary_quads(const std::vector<Hex>& hexes);

}  // namespace femesh
