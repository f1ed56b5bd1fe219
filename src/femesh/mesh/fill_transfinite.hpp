// Interior nodes of a block by transfinite interpolation.
//
// The Gordon-Hall Boolean sum of linear blends in the three directions:
//   X = (Pu + Pv + Pw - PuPv - PvPw - PuPw + PuPvPw) [boundary]
// where Pu blends the two faces i = 0 and i = I, PuPv the four edges along k,
// and PuPvPw the eight corners. It reproduces every boundary node exactly and,
// for flat faces from a trilinear block, reproduces the trilinear map.
//
// Parameters: (u, v, w) = (i/I, j/J, k/K). Input: `nodes` indexed by `grid`
// with every boundary node set; output: every interior node overwritten.
// Cost: O(#nodes), parallel over k-layers.
#pragma once

#include <vector>

#include "femesh/mesh/block_grid.hpp"

namespace femesh {

void fill_transfinite(const BlockGrid& grid, std::vector<Vec3>& nodes);

}  // namespace femesh
