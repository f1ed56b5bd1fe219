// See ray_surface_index.hpp.
#include "femesh/mesh/ray_surface_index.hpp"

#include <algorithm>
#include <limits>

namespace femesh {
namespace {

constexpr Index kLeafSize = 4;
constexpr int kMaxDepth = 64;

// Entry parameter of the segment's slab test against a box, or +inf if it misses within [0, tmax].
double box_entry(const Vec3& lo, const Vec3& hi, const Vec3& from, const Vec3& inv, double tmax) {
  double t0 = 0, t1 = tmax;
  for (int k = 0; k < 3; ++k) {
    double a = (lo[k] - from[k]) * inv[k], b = (hi[k] - from[k]) * inv[k];
    if (a > b) std::swap(a, b);
    // NaN (0 * inf, a segment in the slab's plane) leaves the bounds as they are.
    if (a > t0) t0 = a;
    if (b < t1) t1 = b;
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

// Moller-Trumbore: the parameter of the crossing in [0, tmax], or +inf.
double segment_triangle(const Vec3& from, const Vec3& d, const Vec3* c, double tmax) {
  constexpr double kTol = 1e-12;
  const Vec3 e1 = c[1] - c[0], e2 = c[2] - c[0];
  const Vec3 p = d.cross(e2);
  const double det = e1.dot(p);
  const double scale = e1.norm() * e2.norm() * d.norm();
  if (!(std::abs(det) > 1e-14 * scale)) return std::numeric_limits<double>::infinity();
  const double inv = 1.0 / det;
  const Vec3 s = from - c[0];
  const double u = s.dot(p) * inv;
  if (u < -kTol || u > 1 + kTol) return std::numeric_limits<double>::infinity();
  const Vec3 q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < -kTol || u + v > 1 + kTol) return std::numeric_limits<double>::infinity();
  const double t = e2.dot(q) * inv;
  return t >= 0 && t <= tmax ? t : std::numeric_limits<double>::infinity();
}

}  // namespace

RaySurfaceIndex::RaySurfaceIndex(const TriangleSurface& surface) {
  const Index n = surface.num_triangles();
  std::vector<Vec3> centroids(n);
  for (Index t = 0; t < n; ++t) {
    const Tri& tri = surface.triangles[t];
    centroids[t] = (surface.points[tri[0]] + surface.points[tri[1]] + surface.points[tri[2]]) / 3.0;
  }
  triangles_.resize(n);
  for (Index t = 0; t < n; ++t) triangles_[t] = t;
  // Corners are filled per leaf, after the slots are ordered.
  corners_.resize(3 * static_cast<size_t>(n));
  if (n > 0) {
    nodes_.reserve(2 * static_cast<size_t>(n / kLeafSize + 1));
    build(centroids, 0, n, 0);
  }
  for (Index s = 0; s < n; ++s)
    for (int k = 0; k < 3; ++k)
      corners_[3 * static_cast<size_t>(s) + k] = surface.points[surface.triangles[triangles_[s]][k]];
  // Boxes from the corners, leaves first (children follow their parent).
  for (Index i = static_cast<Index>(nodes_.size()) - 1; i >= 0; --i) {
    Node& nd = nodes_[i];
    Bounds b;
    if (nd.count > 0) {
      for (Index s = nd.first; s < nd.first + nd.count; ++s)
        for (int k = 0; k < 3; ++k) b.add(corners_[3 * static_cast<size_t>(s) + k]);
    } else {
      for (const Node* c : {&nodes_[i + 1], &nodes_[nd.first]}) {
        b.add(c->lo);
        b.add(c->hi);
      }
    }
    nd.lo = b.min;
    nd.hi = b.max;
  }
}

void RaySurfaceIndex::build(const std::vector<Vec3>& centroids, Index begin, Index end,
                            int depth) {
  const Index node = static_cast<Index>(nodes_.size());
  nodes_.push_back(Node{Vec3::Zero(), Vec3::Zero(), begin, end - begin});
  if (end - begin <= kLeafSize || depth + 1 >= kMaxDepth) return;
  Bounds cb;
  for (Index s = begin; s < end; ++s) cb.add(centroids[triangles_[s]]);
  int axis = 0;
  cb.size().maxCoeff(&axis);
  const Index middle = begin + (end - begin) / 2;
  std::nth_element(triangles_.begin() + begin, triangles_.begin() + middle,
                   triangles_.begin() + end,
                   [&](Index a, Index b) { return centroids[a][axis] < centroids[b][axis]; });
  build(centroids, begin, middle, depth + 1);
  nodes_[node].first = static_cast<Index>(nodes_.size());
  nodes_[node].count = 0;
  build(centroids, middle, end, depth + 1);
}

std::optional<RaySurfaceIndex::Hit> RaySurfaceIndex::first_hit(const Vec3& from,
                                                               const Vec3& to) const {
  if (nodes_.empty()) return std::nullopt;
  constexpr double inf = std::numeric_limits<double>::infinity();
  const Vec3 d = to - from;
  const Vec3 inv(1.0 / d[0], 1.0 / d[1], 1.0 / d[2]);
  double best = 1.0;  // prune beyond the segment's end
  Index best_slot = -1;
  struct Pending {
    Index node;
    double entry;
  };
  Pending stack[kMaxDepth];
  int top = 0;
  Index node = 0;
  if (box_entry(nodes_[0].lo, nodes_[0].hi, from, inv, best) == inf) return std::nullopt;
  while (true) {
    const Node& n = nodes_[node];
    if (n.count > 0) {
      for (Index s = n.first; s < n.first + n.count; ++s) {
        const double t = segment_triangle(from, d, &corners_[3 * static_cast<size_t>(s)], best);
        if (t <= best) {
          best = t;
          best_slot = s;
        }
      }
    } else {
      Index near = node + 1, far = n.first;
      double near_t = box_entry(nodes_[near].lo, nodes_[near].hi, from, inv, best);
      double far_t = box_entry(nodes_[far].lo, nodes_[far].hi, from, inv, best);
      if (far_t < near_t) {
        std::swap(near, far);
        std::swap(near_t, far_t);
      }
      if (near_t <= best) {
        if (far_t <= best) stack[top++] = {far, far_t};
        node = near;
        continue;
      }
    }
    while (top > 0 && stack[top - 1].entry > best) --top;
    if (top == 0) break;
    node = stack[--top].node;
  }
  if (best_slot < 0) return std::nullopt;
  return Hit{from + best * d, triangles_[best_slot], best};
}

}  // namespace femesh
