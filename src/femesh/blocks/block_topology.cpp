// See block_topology.hpp.
#include "femesh/blocks/block_topology.hpp"

#include <algorithm>

namespace femesh {

std::array<VertexId, 4> face_vertices(const Block& b, int side) {
  std::array<VertexId, 4> f;
  for (size_t k = 0; k < 4; ++k) {
    f[k] = b.vertices[static_cast<size_t>(hex::kFaces[static_cast<size_t>(side)][k])];
  }
  return f;
}

FaceKey face_key(const Block& b, int side) {
  FaceKey f = face_vertices(b, side);
  std::sort(f.begin(), f.end());
  return f;
}

BlockTopology block_topology(const BlockStructure& s) {
  std::map<EdgeKey, std::vector<BlockEdge>> edges;
  std::map<FaceKey, std::vector<BlockFace>> faces;
  for (const BlockId id : s.block_ids()) {
    const Block& b = s.block(id);
    bool ok = true;
    for (const VertexId v : b.vertices) ok = ok && s.has_vertex(v);
    if (!ok) continue;
    for (int e = 0; e < 12; ++e) edges[block_edge(b, e)].push_back({id, e});
    for (int f = 0; f < 6; ++f) faces[face_key(b, f)].push_back({id, f});
  }
  BlockTopology t;
  t.edges.reserve(edges.size());
  for (auto& [key, uses] : edges) {
    t.edge_index.emplace_hint(t.edge_index.end(), key, static_cast<Index>(t.edges.size()));
    t.edges.push_back({key, std::move(uses)});
  }
  t.faces.reserve(faces.size());
  for (auto& [key, uses] : faces) {
    t.face_index.emplace_hint(t.face_index.end(), key, static_cast<Index>(t.faces.size()));
    t.faces.push_back({key, std::move(uses)});
  }
  return t;
}

}  // namespace femesh
