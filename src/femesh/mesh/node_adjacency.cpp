#include "femesh/mesh/node_adjacency.hpp"

#include <algorithm>

#include "femesh/blocks/hex_convention.hpp"

namespace femesh {

namespace {

// Compressed rows from directed pairs (sorted and deduplicated here).
NodeAdjacency adjacency_from_pairs(Index num_nodes, std::vector<std::pair<Index, Index>>& pairs) {
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  NodeAdjacency adj;
  adj.offsets.assign(static_cast<size_t>(num_nodes) + 1, 0);
  for (const auto& [a, b] : pairs) ++adj.offsets[a + 1];
  for (Index n = 0; n < num_nodes; ++n) adj.offsets[n + 1] += adj.offsets[n];
  adj.neighbours.resize(pairs.size());
  for (size_t p = 0; p < pairs.size(); ++p) adj.neighbours[p] = pairs[p].second;
  return adj;
}

}  // namespace

NodeAdjacency quad_edge_adjacency(Index num_nodes, const std::vector<std::array<Index, 4>>& quads) {
  // Each quad edge in both directions.
  std::vector<std::pair<Index, Index>> pairs;
  pairs.reserve(quads.size() * 8);
  for (const auto& q : quads) {
    for (int e = 0; e < 4; ++e) {
      const Index a = q[e], b = q[(e + 1) % 4];
      pairs.emplace_back(a, b);
      pairs.emplace_back(b, a);
    }
  }
  return adjacency_from_pairs(num_nodes, pairs);
}

NodeAdjacency hex_edge_adjacency(Index num_nodes, const std::vector<Hex>& hexes) {
  std::vector<std::pair<Index, Index>> pairs;
  pairs.reserve(hexes.size() * 24);
  for (const Hex& h : hexes) {
    for (const auto& e : hex::kEdges) {
      pairs.emplace_back(h[e[0]], h[e[1]]);
      pairs.emplace_back(h[e[1]], h[e[0]]);
    }
  }
  return adjacency_from_pairs(num_nodes, pairs);
}

}  // namespace femesh
