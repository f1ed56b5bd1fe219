#include "femesh/mesh/node_hex_incidence.hpp"

namespace femesh {

NodeHexIncidence node_hex_incidence(Index num_nodes, const std::vector<Hex>& hexes) {
  return node_cell_incidence(num_nodes, hexes);
}

}  // namespace femesh
