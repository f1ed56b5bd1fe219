#include "femesh/mesh/node_hex_incidence.hpp"

namespace femesh {

NodeHexIncidence node_hex_incidence(Index num_nodes, const std::vector<Hex>& hexes) {
  NodeHexIncidence inc;
  inc.offsets.assign(static_cast<size_t>(num_nodes) + 1, 0);
  for (const Hex& h : hexes)
    for (Index n : h) ++inc.offsets[n + 1];
  for (Index n = 0; n < num_nodes; ++n) inc.offsets[n + 1] += inc.offsets[n];
  inc.slots.resize(inc.offsets.back());
  std::vector<Index> fill(inc.offsets.begin(), inc.offsets.end() - 1);
  for (Index h = 0; h < static_cast<Index>(hexes.size()); ++h)
    for (int c = 0; c < 8; ++c) inc.slots[fill[hexes[h][c]]++] = 8 * h + c;
  return inc;
}

}  // namespace femesh
