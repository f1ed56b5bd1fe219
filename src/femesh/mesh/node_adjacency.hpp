// Node-to-node adjacency along the edges of a quad surface, in compressed rows.
//
// Input: quads (#Q x 4 node indices into a mesh of num_nodes nodes). Output: for
// every node n, neighbours[offsets[n] .. offsets[n+1]) are the distinct nodes
// joined to n by a quad edge (none for nodes not on the quads).
// Cost: O(#Q) time and memory (rows are filled by counting).
#pragma once

#include <array>
#include <vector>

#include "femesh/core/types.hpp"

namespace femesh {

struct NodeAdjacency {
  std::vector<Index> offsets;     // num_nodes + 1
  std::vector<Index> neighbours;  // offsets.back()

  Index degree(Index n) const { return offsets[n + 1] - offsets[n]; }
};

NodeAdjacency quad_edge_adjacency(Index num_nodes, const std::vector<std::array<Index, 4>>& quads);

// Nodes that share a quad (its edges and its diagonals): the nodes whose moves
// change a common quad.
NodeAdjacency quad_node_adjacency(Index num_nodes, const std::vector<std::array<Index, 4>>& quads);

// The same along the 12 edges of every hex.
NodeAdjacency hex_edge_adjacency(Index num_nodes, const std::vector<Hex>& hexes);

// Nodes that share a hex (up to 26 for a structured grid): the nodes whose
// moves change a common element.
NodeAdjacency hex_node_adjacency(Index num_nodes, const std::vector<Hex>& hexes);

// Greedy colouring of the nodes in `which` (in their order, so it is
// deterministic): no two neighbours share a colour. Returns, per colour, the
// positions in `which` of its nodes. A structured quad grid needs two colours,
// a hex grid's hex_node_adjacency eight; irregular vertices add a few. Nodes of
// one colour can move in parallel, each from its neighbours' newest positions
// (Gauss-Seidel), with a result independent of the thread count.
std::vector<std::vector<size_t>> colour_classes(const NodeAdjacency& adjacency,
                                                const std::vector<Index>& which);

}  // namespace femesh
