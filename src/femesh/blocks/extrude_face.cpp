// See extrude_face.hpp.
#include "femesh/blocks/extrude_face.hpp"

#include <cmath>
#include <set>

#include "femesh/blocks/move_edits.hpp"
#include "femesh/core/error.hpp"

namespace femesh {

BlockStructure edit_structure(const BlockStructure& s, const ExtrudeFace& e) {
  require_face(s, e.face);
  const std::string where = item_name(e.face.block);
  if (!(std::isfinite(e.distance) && e.distance > 0)) {
    throw InputError(where, "extrusion distance must be a positive number");
  }
  const Block& b = s.block(e.face.block);
  const FaceKey key = face_key(b, e.face.side);
  for (const BlockId other : s.block_ids()) {
    if (other == e.face.block) continue;
    for (int side = 0; side < 6; ++side) {
      if (face_key(s.block(other), side) == key) {
        throw InputError(where, "face " + std::to_string(e.face.side) + " is shared with " +
                                    item_name(other) + "; only an exterior face can be extruded");
      }
    }
  }
  const auto f = face_vertices(b, e.face.side);
  std::array<Vec3, 4> p;
  for (size_t k = 0; k < 4; ++k) p[k] = s.vertex(f[k]).position;
  Vec3 normal = Vec3::Zero();
  for (size_t k = 0; k < 4; ++k) normal += p[k].cross(p[(k + 1) % 4]);
  if (!(normal.norm() > 0))
    throw InputError(where, "face " + std::to_string(e.face.side) + " is degenerate");
  normal.normalize();

  // The face's mean element size gives the extrusion's divisions.
  double size_sum = 0;
  for (size_t k = 0; k < 4; ++k) {
    const auto it = s.seeds.find(make_edge_key(f[k], f[(k + 1) % 4]));
    const Index n = it != s.seeds.end() ? std::max<Index>(it->second.divisions, 1) : 1;
    size_sum += (p[(k + 1) % 4] - p[k]).norm() / n;
  }
  const double size = size_sum / 4;
  const Index divisions =
      size > 0 ? std::max<Index>(1, static_cast<Index>(std::lround(e.distance / size))) : 1;

  BlockStructure out = s;
  Block nb;
  for (size_t k = 0; k < 4; ++k) {
    nb.vertices[k] = f[k];
    nb.vertices[k + 4] = out.add_vertex(Vertex{p[k] + e.distance * normal, false});
    out.seeds[make_edge_key(nb.vertices[k], nb.vertices[k + 4])] = EdgeSeed{divisions, 1.0};
  }
  out.add_block(nb);
  return out;
}

BlockStructure edit_structure(const BlockStructure& s, const DeleteBlock& e) {
  (void)s.block(e.block);
  BlockStructure out = s;
  out.blocks[static_cast<size_t>(e.block.value)].reset();
  std::set<VertexId> used;
  std::set<EdgeKey> edges;
  for (const BlockId id : out.block_ids()) {
    const Block& b = out.block(id);
    used.insert(b.vertices.begin(), b.vertices.end());
    for (int k = 0; k < 12; ++k) edges.insert(block_edge(b, k));
  }
  for (const VertexId v : s.block(e.block).vertices) {
    if (!used.count(v)) out.vertices[static_cast<size_t>(v.value)].reset();
  }
  for (auto it = out.seeds.begin(); it != out.seeds.end();) {
    it = edges.count(it->first) ? std::next(it) : out.seeds.erase(it);
  }
  out.trim_tail();
  return out;
}

}  // namespace femesh
