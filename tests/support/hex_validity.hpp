// The hexes of a mesh not proven valid, counted directly: a hex is valid when
// every one of the 27 Bernstein coefficients of its det J is positive
// (quality/jacobian_bernstein.hpp), so one whose smallest is <= 0 is counted.
// The mesh tests' shared check (a valid mesh: 0). Cost O(#H).
#pragma once

#include "femesh/core/hex_mesh.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"

namespace femesh::test {

inline Index num_not_proven_valid(const HexMesh& mesh) {
  Index n = 0;
  for (const Hex& h : mesh.hexes) {
    HexCorners x;
    for (int c = 0; c < 8; ++c) x[c] = mesh.nodes[h[c]];
    n += min_jacobian_bound(x) <= 0 ? 1 : 0;
  }
  return n;
}

}  // namespace femesh::test
