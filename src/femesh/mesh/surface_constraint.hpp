// The surface that a mesh's surface nodes must stay on: its triangles (for
// normals) and its closest-point index. A non-owning view, cheap to copy.
#pragma once

#include "femesh/surface/closest_point_index.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

struct SurfaceConstraint {
  const TriangleSurface& surface;
  const ClosestPointIndex& index;

  Vec3 closest(const Vec3& x) const { return index.closest(x).point; }

  // Unit normal of triangle t (zero for a degenerate triangle or t < 0).
  Vec3 triangle_normal(Index triangle) const {
    if (triangle < 0) return Vec3::Zero();
    const Tri& t = surface.triangles[triangle];
    const auto& p = surface.points;
    const Vec3 n = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
    const double len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3::Zero();
  }

  // Unit normal of the triangle closest to x.
  Vec3 normal_at(const Vec3& x) const { return triangle_normal(index.closest(x).triangle); }
};

}  // namespace femesh
