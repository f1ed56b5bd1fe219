// The exact closest point of a triangle surface to query points.
//
// Built once from a surface (#T triangles, any units), then queried: the point
// of the surface's triangles (their whole area, not only the vertices) nearest
// to a query, the triangle it lies on, and the squared distance. Ties between
// triangles sharing the point go to one of them.
// Method: a bounding-volume hierarchy of axis-aligned boxes (median split on
// the longest axis, leaves of up to 4 triangles), traversed nearest box first
// and pruned by the best distance so far; each leaf triangle is tested with
// closest_point_on_triangle (Ericson). Exact up to floating-point rounding.
// Measured faster than CGAL's AABB tree on bone surfaces (see
// bench/closest_point_bench.cpp). Build O(#T log #T), memory about 100 bytes a
// triangle, query O(log #T) typically.
// Thread safety: closest() is const and may be called from many threads. A
// moved-from index may only be destroyed or assigned to.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "femesh/core/types.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

class ClosestPointIndex {
 public:
  struct Hit {
    Vec3 point;               // on the surface
    Index triangle;           // index into the surface's triangles; -1 for an empty surface
    double distance_squared;  // +infinity for an empty surface (then point is NaN)
  };

  // The surface's points and triangles are copied: it need not outlive the index.
  explicit ClosestPointIndex(const TriangleSurface& surface);
  ~ClosestPointIndex();
  ClosestPointIndex(ClosestPointIndex&&) noexcept;
  ClosestPointIndex& operator=(ClosestPointIndex&&) noexcept;

  Hit closest(const Vec3& query) const;

  // The same point and distance (a tie may name another triangle), found faster when `hint` (a
  // triangle index, e.g. the one a node was on before a small move) is near the answer: the hint's
  // closest point seeds the pruning bound, so the search only has to look at what could be nearer.
  // Still exact. An out-of-range hint is ignored.
  Hit closest(const Vec3& query, Index hint) const;
  Index num_triangles() const;

 private:
  struct Impl;
  std::unique_ptr<const Impl> impl_;
};

// closest() for every query, in parallel (oneTBB); hits[i] belongs to queries[i].
std::vector<ClosestPointIndex::Hit> closest_points(const ClosestPointIndex& index,
                                                   std::span<const Vec3> queries);

}  // namespace femesh
