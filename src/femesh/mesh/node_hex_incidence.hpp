// Which hexes meet at each node, and as which of their corners.
//
// Input: hexes (#H x 8 node indices into a mesh of num_nodes nodes). Output,
// in compressed rows: for node n, slots[offsets[n] .. offsets[n+1]) are
// 8 h + c for every hex h whose corner c is n, in increasing order of h (so a
// sum over them has a fixed order). Cost: O(#H) time and memory, by counting.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "femesh/core/types.hpp"

namespace femesh {

struct NodeHexIncidence {
  std::vector<Index> offsets;  // num_nodes + 1
  std::vector<Index> slots;    // 8 h + c, offsets.back() of them

  Index degree(Index n) const { return offsets[n + 1] - offsets[n]; }
};

NodeHexIncidence node_hex_incidence(Index num_nodes, const std::vector<Hex>& hexes);

// The same for any cells of K corners (quads: K = 4): slots are K c + k.
template <std::size_t K>
NodeHexIncidence node_cell_incidence(Index num_nodes,
                                     const std::vector<std::array<Index, K>>& cells) {
  NodeHexIncidence inc;
  inc.offsets.assign(static_cast<size_t>(num_nodes) + 1, 0);
  for (const auto& cell : cells)
    for (Index n : cell) ++inc.offsets[n + 1];
  for (Index n = 0; n < num_nodes; ++n) inc.offsets[n + 1] += inc.offsets[n];
  inc.slots.resize(inc.offsets.back());
  std::vector<Index> fill(inc.offsets.begin(), inc.offsets.end() - 1);
  for (Index c = 0; c < static_cast<Index>(cells.size()); ++c)
    for (std::size_t k = 0; k < K; ++k)
      inc.slots[fill[cells[c][k]]++] = static_cast<Index>(K) * c + static_cast<Index>(k);
  return inc;
}

}  // namespace femesh
