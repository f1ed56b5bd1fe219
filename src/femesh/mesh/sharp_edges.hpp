// The surface's sharp edges, along which surface nodes may only slide.
//
// An edge is sharp if its two triangles' normals are more than 45 degrees
// apart (a box's, an implant's, a crease of a bone's triangles) or it is a
// boundary edge (an open surface's rim). A surface node on one must stay on
// it: sliding it off onto a face cuts the corner the edge makes (a box meshed
// at 3 x 3 x 6 lost 0.06 % of its volume to one edge node moved a quarter of
// an element onto a face). It may still slide along the edge, which keeps the
// shape and lets nodes crowded on a rim spread out. Where sharp edges meet
// other than in twos (a box's corner, where a rim meets a crease), or two
// meet at more than 45 degrees (a square rim's corner), a node stays put.
//
// locate() says where a point on a triangle is: off every sharp edge, on one
// (with the edge's direction; at a vertex joining two, the direction through
// it), or pinned. Build O(T) (a hash of the edges); queries O(1).
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>

#include "femesh/mesh/surface_constraint.hpp"

namespace femesh {

class SharpEdges {
 public:
  explicit SharpEdges(const SurfaceConstraint& surface);

  enum class Place { off, on_edge, pinned };
  struct Location {
    Place place = Place::off;
    Vec3 direction = Vec3::Zero();  // unit, along the edge (on_edge)
  };
  // p lies on triangle t (a closest point on the surface); to rounding.
  Location locate(const Vec3& p, Index t) const;

  Vec3 normal(Index t) const { return surface_.triangle_normal(t); }
  bool empty() const { return sharp_.empty(); }

  static constexpr double kCos45 = 0.70710678118654752;

 private:
  static std::uint64_t key(Index a, Index b) {
    if (a > b) std::swap(a, b);
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
  }
  // The sharp edges at a vertex: how many, and the other ends of the first two.
  struct VertexEdges {
    int count = 0;
    std::array<Index, 2> other{-1, -1};
  };
  Location at_vertex(Index v) const;

  SurfaceConstraint surface_;
  std::unordered_set<std::uint64_t> sharp_;
  std::unordered_map<Index, VertexEdges> vertices_;
};

}  // namespace femesh
