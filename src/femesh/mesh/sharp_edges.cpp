#include "femesh/mesh/sharp_edges.hpp"

#include <algorithm>

namespace femesh {

SharpEdges::SharpEdges(const SurfaceConstraint& surface) : surface_(surface) {
  const TriangleSurface& s = surface.surface;
  std::unordered_map<std::uint64_t, std::pair<Index, int>> first;  // edge: triangle, count
  for (Index t = 0; t < s.num_triangles(); ++t)
    for (int e = 0; e < 3; ++e) {
      const std::uint64_t k = key(s.triangles[t][e], s.triangles[t][(e + 1) % 3]);
      auto [it, inserted] = first.try_emplace(k, t, 1);
      if (inserted) continue;
      ++it->second.second;
      if (normal(it->second.first).dot(normal(t)) < kCos45) sharp_.insert(k);
    }
  for (const auto& [k, use] : first)
    if (use.second == 1) sharp_.insert(k);
  // In key order, so that which two ends a vertex keeps does not depend on
  // the hash table's iteration order.
  std::vector<std::uint64_t> keys(sharp_.begin(), sharp_.end());
  std::sort(keys.begin(), keys.end());
  for (const std::uint64_t k : keys) {
    const Index a = static_cast<Index>(k >> 32), b = static_cast<Index>(k & 0xffffffffu);
    for (const auto& [v, w] : {std::pair{a, b}, std::pair{b, a}}) {
      VertexEdges& ve = vertices_[v];
      if (ve.count < 2) ve.other[ve.count] = w;
      ++ve.count;
    }
  }
}

SharpEdges::Location SharpEdges::at_vertex(Index v) const {
  const auto it = vertices_.find(v);
  if (it == vertices_.end()) return {};
  if (it->second.count != 2) return {.place = Place::pinned};
  // Two that turn by more than 45 degrees make a corner (a square rim's):
  // pinned too, or a node there could leave it along either edge.
  const auto& p = surface_.surface.points;
  const Vec3 in = (p[v] - p[it->second.other[0]]).normalized();
  const Vec3 out = (p[it->second.other[1]] - p[v]).normalized();
  if (!(in.dot(out) >= kCos45)) return {.place = Place::pinned};
  return {.place = Place::on_edge, .direction = (in + out).normalized()};
}

SharpEdges::Location SharpEdges::locate(const Vec3& p, Index t) const {
  if (t < 0 || sharp_.empty()) return {};
  const TriangleSurface& s = surface_.surface;
  const Tri& tri = s.triangles[t];
  // A vertex first: the point may sit on a vertex joining sharp edges of
  // other triangles than t.
  for (int c = 0; c < 3; ++c) {
    const Vec3& q = s.points[tri[c]];
    const double scale = (s.points[tri[(c + 1) % 3]] - q).norm();
    if ((p - q).norm() <= 1e-9 * scale) return at_vertex(tri[c]);
  }
  for (int e = 0; e < 3; ++e) {
    const Index a = tri[e], b = tri[(e + 1) % 3];
    if (!sharp_.count(key(a, b))) continue;
    const Vec3 &pa = s.points[a], &pb = s.points[b];
    const Vec3 ab = pb - pa;
    const double len = ab.norm();
    if (!(len > 0)) continue;
    const double t01 = std::clamp((p - pa).dot(ab) / (len * len), 0.0, 1.0);
    if ((pa + t01 * ab - p).norm() <= 1e-9 * len) {
      return {.place = Place::on_edge, .direction = ab / len};
    }
  }
  return {};
}

}  // namespace femesh
