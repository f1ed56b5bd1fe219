// The structured grid of nodes inside one block with divisions (I, J, K).
//
// Node (i, j, k), 0 <= i <= I etc., has index i + (I+1) * (j + (J+1) * k);
// hex (i, j, k), 0 <= i < I, has corners at nodes (i + u, j + v, k + w) for the
// 8 corners (u, v, w) of hex_convention, so hex and block share orientation.
#pragma once

#include <vector>

#include "femesh/blocks/block_divisions.hpp"

namespace femesh {

struct BlockGrid {
  Divisions div;  // elements along i, j, k

  Index ni() const { return div[0] + 1; }
  Index nj() const { return div[1] + 1; }
  Index nk() const { return div[2] + 1; }
  Index num_nodes() const { return ni() * nj() * nk(); }
  Index num_hexes() const { return div[0] * div[1] * div[2]; }
  Index node(Index i, Index j, Index k) const { return i + ni() * (j + nj() * k); }
  bool on_boundary(Index i, Index j, Index k) const {
    return i == 0 || j == 0 || k == 0 || i == div[0] || j == div[1] || k == div[2];
  }

  // The 8 node indices of hex (i, j, k) in VTK / C3D8 order. If `flip`, the
  // top and bottom faces are swapped, which reverses the orientation: used
  // for a left-handed block so that every hex is positively oriented.
  Hex hex(Index i, Index j, Index k, bool flip) const;

  // Indices of all boundary nodes, in increasing order.
  std::vector<Index> boundary_nodes() const;

  // The nodes along block edge e (hex_convention's kEdges), from its first
  // corner to its second, both included.
  std::vector<Index> edge_chain(int e) const;

  // Boundary nodes that lie on exactly one block face (not on a block edge).
  std::vector<Index> face_interior_nodes() const;

  // The boundary quads (4 node indices each, outward for a right-handed block).
  std::vector<std::array<Index, 4>> boundary_quads() const;
};

}  // namespace femesh
