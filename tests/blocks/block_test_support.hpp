// What the block-structure tests share: grids of unit blocks sharing vertices.
#pragma once

#include <map>
#include <tuple>

#include "femesh/blocks/block_structure.hpp"
#include "femesh/blocks/edge_chains.hpp"

namespace femesh::test {

// nx*ny*nz unit cubes, right-handed, sharing vertices; block (i,j,k) has id
// i + nx*(j + ny*k); every chain gets `divisions`.
inline BlockStructure block_grid(int nx, int ny, int nz, Index divisions = 4) {
  BlockStructure s;
  std::map<std::tuple<int, int, int>, VertexId> ids;
  auto vertex = [&](int i, int j, int k) {
    const auto key = std::make_tuple(i, j, k);
    const auto it = ids.find(key);
    if (it != ids.end()) return it->second;
    const VertexId v = s.add_vertex(Vertex{Vec3(i, j, k), false});
    ids.emplace(key, v);
    return v;
  };
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        Block b;
        for (int c = 0; c < 8; ++c) {
          const auto& uvw = hex::kCornerUvw[static_cast<size_t>(c)];
          b.vertices[static_cast<size_t>(c)] = vertex(i + uvw[0], j + uvw[1], k + uvw[2]);
        }
        s.add_block(b);
      }
    }
  }
  fill_chain_seeds(s, divisions);
  return s;
}

}  // namespace femesh::test
