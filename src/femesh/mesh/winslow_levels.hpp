// The coarser levels of a multiblock mesh for the elliptic interior's nested
// start (winslow_nodes.hpp): level s has every 2^s-th node of each block
// along each axis, and its hexes join them as the block's grid does.
//
// Blocks share a face's nodes (one global node per structure vertex, edge and
// face node), and with every division even a shared node has the same parity
// in both blocks, so each level is a conforming mesh of its own. The levels
// stop where a division is no longer divisible by the next power of 2, or
// where a block would have fewer than min_divisions hexes along an axis
// (too coarse to say anything about the shape). Cost: O(nodes), once.
#pragma once

#include <vector>

#include "femesh/mesh/block_grid.hpp"
#include "femesh/mesh/winslow_nodes.hpp"

namespace femesh {

// One block of the mesh: its grid, whether its hexes are flipped
// (BlockGrid::hex), and the mesh node of each grid node.
struct StructuredBlockNodes {
  const BlockGrid* grid = nullptr;
  bool flip = false;
  const std::vector<Index>* global = nullptr;
};

// Levels 1, 2, ... (the finest first), as winslow_nodes takes them; empty
// when no block can be coarsened. num_nodes: the mesh's.
std::vector<WinslowLevel> coarser_block_levels(const std::vector<StructuredBlockNodes>& blocks,
                                               Index num_nodes, Index min_divisions = 4);

}  // namespace femesh
