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

namespace femesh {

void smooth_interior_nodes(const BlockGrid& grid, int iterations, std::vector<Vec3>& nodes);

}  // namespace femesh
