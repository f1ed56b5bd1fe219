#include "femesh/surface/closest_point_index.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>

#include "femesh/surface/closest_point_on_triangle.hpp"

namespace femesh {
namespace {

constexpr Index kLeafSize = 4;
constexpr int kMaxDepth = 64;  // median splits: depth ~ log2(#T / kLeafSize)

// Interior nodes store their left child right after themselves.
struct Node {
  double lo[3];
  double hi[3];
  Index first;  // leaf: its first slot; interior: the right child
  Index count;  // leaf: number of slots (> 0); interior: 0
};

double box_distance_squared(const Node& n, const Vec3& q) {
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double below = n.lo[k] - q[k];
    const double above = q[k] - n.hi[k];
    const double d = std::max({below, above, 0.0});
    d2 += d * d;
  }
  return d2;
}

}  // namespace

struct ClosestPointIndex::Impl {
  std::vector<Node> nodes;
  std::vector<Vec3> corners;            // 3 per slot, slots in leaf order
  std::vector<Index> triangles;         // the surface triangle of each slot
  std::vector<Index> slot_of_triangle;  // inverse of `triangles`

  explicit Impl(const TriangleSurface& surface) {
    const Index n = surface.num_triangles();
    std::vector<Vec3> centroids(n);
    for (Index t = 0; t < n; ++t) {
      const Tri& tri = surface.triangles[t];
      centroids[t] =
          (surface.points[tri[0]] + surface.points[tri[1]] + surface.points[tri[2]]) / 3.0;
    }
    triangles.resize(n);
    for (Index t = 0; t < n; ++t) triangles[t] = t;
    if (n > 0) {
      nodes.reserve(2 * static_cast<std::size_t>(n / kLeafSize + 1));
      build(surface, centroids, 0, n, 0);
    }
    slot_of_triangle.resize(n);
    for (Index slot = 0; slot < n; ++slot) slot_of_triangle[triangles[slot]] = slot;
    corners.reserve(3 * static_cast<std::size_t>(n));
    for (const Index t : triangles) {
      for (const Index v : surface.triangles[t]) corners.push_back(surface.points[v]);
    }
  }

  // Builds the subtree of slots [begin, end) at the end of `nodes`.
  void build(const TriangleSurface& surface, const std::vector<Vec3>& centroids, Index begin,
             Index end, int depth) {
    const Index node = static_cast<Index>(nodes.size());
    nodes.emplace_back();
    Bounds box, centroid_box;
    for (Index s = begin; s < end; ++s) {
      for (const Index v : surface.triangles[triangles[s]]) box.add(surface.points[v]);
      centroid_box.add(centroids[triangles[s]]);
    }
    for (int k = 0; k < 3; ++k) {
      nodes[node].lo[k] = box.min[k];
      nodes[node].hi[k] = box.max[k];
    }
    if (end - begin <= kLeafSize || depth + 1 >= kMaxDepth) {
      nodes[node].first = begin;
      nodes[node].count = end - begin;
      return;
    }
    int axis = 0;
    centroid_box.size().maxCoeff(&axis);
    const Index middle = begin + (end - begin) / 2;
    std::nth_element(triangles.begin() + begin, triangles.begin() + middle, triangles.begin() + end,
                     [&](Index a, Index b) { return centroids[a][axis] < centroids[b][axis]; });
    build(surface, centroids, begin, middle, depth + 1);
    nodes[node].first = static_cast<Index>(nodes.size());
    nodes[node].count = 0;
    build(surface, centroids, middle, end, depth + 1);
  }

  Hit closest(const Vec3& q, Index hint = -1) const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    Hit hit{Vec3::Constant(std::numeric_limits<double>::quiet_NaN()), -1, inf};
    if (nodes.empty()) return hit;
    Index best_slot = -1;
    if (hint >= 0 && hint < static_cast<Index>(slot_of_triangle.size())) {
      const Index s = slot_of_triangle[hint];
      const Vec3* c = &corners[3 * static_cast<std::size_t>(s)];
      hit.point = closest_point_on_triangle(q, c[0], c[1], c[2]);
      hit.distance_squared = (hit.point - q).squaredNorm();
      best_slot = s;
    }
    struct Pending {
      Index node;
      double distance_squared;
    };
    Pending stack[kMaxDepth];
    int top = 0;
    Index node = 0;
    while (true) {
      const Node& n = nodes[node];
      if (n.count > 0) {
        for (Index s = n.first; s < n.first + n.count; ++s) {
          const Vec3* c = &corners[3 * static_cast<std::size_t>(s)];
          const Vec3 p = closest_point_on_triangle(q, c[0], c[1], c[2]);
          const double d2 = (p - q).squaredNorm();
          if (d2 < hit.distance_squared) {
            hit.distance_squared = d2;
            hit.point = p;
            best_slot = s;
          }
        }
      } else {
        Index near = node + 1;
        Index far = n.first;
        double near_d2 = box_distance_squared(nodes[near], q);
        double far_d2 = box_distance_squared(nodes[far], q);
        if (far_d2 < near_d2) {
          std::swap(near, far);
          std::swap(near_d2, far_d2);
        }
        if (near_d2 < hit.distance_squared) {
          if (far_d2 < hit.distance_squared) stack[top++] = {far, far_d2};
          node = near;
          continue;
        }
      }
      // Next pending subtree that may still hold something nearer.
      while (top > 0 && stack[top - 1].distance_squared >= hit.distance_squared) --top;
      if (top == 0) break;
      node = stack[--top].node;
    }
    if (best_slot >= 0) hit.triangle = triangles[best_slot];  // else a NaN query
    return hit;
  }
};

ClosestPointIndex::ClosestPointIndex(const TriangleSurface& surface)
    : impl_(std::make_unique<const Impl>(surface)) {}
ClosestPointIndex::~ClosestPointIndex() = default;
ClosestPointIndex::ClosestPointIndex(ClosestPointIndex&&) noexcept = default;
ClosestPointIndex& ClosestPointIndex::operator=(ClosestPointIndex&&) noexcept = default;

ClosestPointIndex::Hit ClosestPointIndex::closest(const Vec3& query) const {
  return impl_->closest(query);
}

ClosestPointIndex::Hit ClosestPointIndex::closest(const Vec3& query, Index hint) const {
  return impl_->closest(query, hint);
}

Index ClosestPointIndex::num_triangles() const {
  return static_cast<Index>(impl_->triangles.size());
}

std::vector<ClosestPointIndex::Hit> closest_points(const ClosestPointIndex& index,
                                                   std::span<const Vec3> queries) {
  std::vector<ClosestPointIndex::Hit> hits(queries.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 256),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        hits[i] = index.closest(queries[i]);
                      }
                    });
  return hits;
}

}  // namespace femesh
