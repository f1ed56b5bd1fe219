// Laplacian smoothing of a block's interior nodes, from the transfinite start.
//
// Each iteration moves every interior node of the block grid to the mean of
// its 6 grid neighbours (Jacobi, boundary nodes fixed). Transfinite
// interpolation blends opposite faces linearly, so where the faces' grids
// disagree (a thin or curved bone) its first layers can fold; a few dozen
// Laplacian iterations straighten them while keeping the grid's spacing.
// The elliptic (Winslow) interior of a later stage replaces it.
// Cost: O(iterations * #nodes), parallel over k-layers.
#pragma once

#include <vector>

#include "femesh/mesh/block_grid.hpp"
#include "femesh/mesh/node_adjacency.hpp"

namespace femesh {

void smooth_interior_nodes(const BlockGrid& grid, int iterations, std::vector<Vec3>& nodes);

// The same on any mesh: the nodes in `which` move to the mean of their
// neighbours along `adjacency` (hex edges), the others stay.
void smooth_interior_nodes(const NodeAdjacency& adjacency, const std::vector<Index>& which,
                           int iterations, std::vector<Vec3>& nodes);

}  // namespace femesh
