// Which hexes meet at each node, and as which of their corners.
//
// Input: hexes (#H x 8 node indices into a mesh of num_nodes nodes). Output,
// in compressed rows: for node n, slots[offsets[n] .. offsets[n+1]) are
// 8 h + c for every hex h whose corner c is n, in increasing order of h (so a
// sum over them has a fixed order). Cost: O(#H) time and memory, by counting.
#pragma once

#include <vector>

#include "femesh/core/types.hpp"

namespace femesh {

struct NodeHexIncidence {
  std::vector<Index> offsets;  // num_nodes + 1
  std::vector<Index> slots;    // 8 h + c, offsets.back() of them

  Index degree(Index n) const { return offsets[n + 1] - offsets[n]; }
};

NodeHexIncidence node_hex_incidence(Index num_nodes, const std::vector<Hex>& hexes);

}  // namespace femesh
