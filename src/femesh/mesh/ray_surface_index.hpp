// The first crossing of a triangle surface along a segment (ray casting).
//
// Why: closest-point projection sends every node outside a convex stretch of
// the surface to the few triangles nearest to it (the normal cone of the
// region), which crowds a block's corner region into flat hexes; projecting
// along lines that keep the grid's layout (project_nodes_along) needs the
// crossing of a segment with the surface instead.
// Method: a bounding-volume hierarchy of axis-aligned boxes (median split on
// the longest axis of the centroids, leaves of up to 4 triangles), traversed
// nearest box first and pruned by the nearest crossing so far; each leaf
// triangle tested by Moller-Trumbore, edges and vertices included (a
// tolerance of 1e-12 in the barycentric coordinates), so a segment through a
// shared edge is not missed. Build O(#T log #T), query O(log #T) typically.
// Thread safety: first_hit() is const and may be called from many threads.
#pragma once

#include <optional>
#include <vector>

#include "femesh/core/types.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

class RaySurfaceIndex {
 public:
  struct Hit {
    Vec3 point;
    Index triangle;
    double t;  // point = from + t (to - from), t in [0, 1]
  };

  // The surface's points and triangles are copied.
  explicit RaySurfaceIndex(const TriangleSurface& surface);

  // The crossing of the segment from `from` to `to` nearest to `from`, if any.
  std::optional<Hit> first_hit(const Vec3& from, const Vec3& to) const;

 private:
  struct Node {
    Vec3 lo, hi;
    Index first;  // leaf: first slot; interior: the right child (the left is next)
    Index count;  // leaf: number of slots (> 0); interior: 0
  };
  void build(const std::vector<Vec3>& centroids, Index begin, Index end, int depth);

  std::vector<Node> nodes_;
  std::vector<Vec3> corners_;     // 3 per slot, in leaf order
  std::vector<Index> triangles_;  // the surface triangle of each slot
};

}  // namespace femesh
