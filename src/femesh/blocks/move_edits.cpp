// See move_edits.hpp.
#include "femesh/blocks/move_edits.hpp"

#include <set>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

void require_finite(const Vec3& v, const std::string& what) {
  if (!v.allFinite()) throw InputError(what, "must be 3 finite numbers");
}

BlockStructure move_vertices(const BlockStructure& s, const std::set<VertexId>& ids,
                             const Vec3& by) {
  require_finite(by, "move vector");
  for (const VertexId v : ids) {
    if (s.vertex(v).locked) throw InputError(item_name(v), "is locked; unlock it first");
  }
  BlockStructure out = s;
  for (const VertexId v : ids) out.vertex(v).position += by;
  return out;
}

}  // namespace

void require_face(const BlockStructure& s, const BlockFace& f) {
  (void)s.block(f.block);
  if (f.side < 0 || f.side > 5) {
    throw InputError(item_name(f.block), "has no face " + std::to_string(f.side) +
                                             "; faces are 0..5 (u=0, u=1, v=0, v=1, w=0, w=1)");
  }
}

BlockStructure edit_structure(const BlockStructure& s, const MoveVertex& e) {
  if (e.by.has_value() == e.to.has_value()) {
    throw InputError("move_vertex", "give exactly one of a vector (by) and a position (to)");
  }
  if (e.to) {
    require_finite(*e.to, "position");
    return move_vertices(s, {e.vertex}, *e.to - s.vertex(e.vertex).position);
  }
  return move_vertices(s, {e.vertex}, *e.by);
}

BlockStructure edit_structure(const BlockStructure& s, const MoveEdge& e) {
  const EdgeKey key = make_edge_key(e.edge.a, e.edge.b);
  (void)s.vertex(key.a);
  (void)s.vertex(key.b);
  bool found = false;
  for (const BlockId b : s.block_ids()) {
    for (int k = 0; k < 12 && !found; ++k) found = block_edge(s.block(b), k) == key;
    if (found) break;
  }
  if (!found) throw InputError(item_name(key), "is not an edge of any block");
  return move_vertices(s, {key.a, key.b}, e.by);
}

BlockStructure edit_structure(const BlockStructure& s, const MoveFace& e) {
  require_face(s, e.face);
  const auto f = face_vertices(s.block(e.face.block), e.face.side);
  return move_vertices(s, {f.begin(), f.end()}, e.by);
}

BlockStructure edit_structure(const BlockStructure& s, const LockVertex& e) {
  BlockStructure out = s;
  out.vertex(e.vertex).locked = true;
  return out;
}

BlockStructure edit_structure(const BlockStructure& s, const UnlockVertex& e) {
  BlockStructure out = s;
  out.vertex(e.vertex).locked = false;
  return out;
}

}  // namespace femesh
