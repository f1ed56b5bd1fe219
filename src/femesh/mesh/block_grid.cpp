#include "femesh/mesh/block_grid.hpp"

namespace femesh {

Hex BlockGrid::hex(Index i, Index j, Index k, bool flip) const {
  Hex h;
  for (int c = 0; c < 8; ++c) {
    const auto& uvw = hex::kCornerUvw[c];
    h[c] = node(i + uvw[0], j + uvw[1], k + uvw[2]);
  }
  if (flip) {
    for (int c = 0; c < 4; ++c) std::swap(h[c], h[c + 4]);
  }
  return h;
}

std::vector<Index> BlockGrid::boundary_nodes() const {
  std::vector<Index> out;
  out.reserve(2 * (ni() * nj() + nj() * nk() + ni() * nk()));
  for (Index k = 0; k < nk(); ++k) {
    for (Index j = 0; j < nj(); ++j) {
      const bool side = k == 0 || j == 0 || k == div[2] || j == div[1];
      if (side) {
        for (Index i = 0; i < ni(); ++i) out.push_back(node(i, j, k));
      } else {
        out.push_back(node(0, j, k));
        out.push_back(node(div[0], j, k));
      }
    }
  }
  return out;
}

std::vector<Index> BlockGrid::edge_chain(int e) const {
  const auto& from = hex::kCornerUvw[hex::kEdges[e][0]];
  const int axis = e / 4;
  std::vector<Index> chain;
  chain.reserve(div[axis] + 1);
  std::array<Index, 3> ijk{};
  for (int a = 0; a < 3; ++a) ijk[a] = from[a] ? div[a] : 0;
  for (Index t = 0; t <= div[axis]; ++t) {
    ijk[axis] = t;
    chain.push_back(node(ijk[0], ijk[1], ijk[2]));
  }
  return chain;
}

std::vector<Index> BlockGrid::face_interior_nodes() const {
  std::vector<Index> out;
  for (Index n : boundary_nodes()) {
    const Index i = n % ni(), j = (n / ni()) % nj(), k = n / (ni() * nj());
    const int faces = (i == 0 || i == div[0]) + (j == 0 || j == div[1]) + (k == 0 || k == div[2]);
    if (faces == 1) out.push_back(n);
  }
  return out;
}

std::vector<std::array<Index, 4>> BlockGrid::boundary_quads() const {
  std::vector<std::array<Index, 4>> quads;
  // For each of the 6 faces of the block, the grid of quads on it, built from
  // the faces of the boundary hexes so that the orientation follows kFaces.
  for (int f = 0; f < 6; ++f) {
    const int axis = f / 2;
    const bool high = f % 2 == 1;
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (Index s = 0; s < div[a2]; ++s) {
      for (Index r = 0; r < div[a1]; ++r) {
        std::array<Index, 3> ijk{};
        ijk[axis] = high ? div[axis] - 1 : 0;
        ijk[a1] = r;
        ijk[a2] = s;
        const Hex h = hex(ijk[0], ijk[1], ijk[2], false);
        const auto& face = hex::kFaces[f];
        quads.push_back({h[face[0]], h[face[1]], h[face[2]], h[face[3]]});
      }
    }
  }
  return quads;
}

}  // namespace femesh
