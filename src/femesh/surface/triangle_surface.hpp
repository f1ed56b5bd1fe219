// A triangulated surface: the input of meshing (a bone, an implant).
//
// Plain data: `points` (#P) and `triangles` (#T, each three indices into
// points, counter-clockwise seen from outside for a consistently oriented
// closed surface). Units are those of the file times any --scale.
#pragma once

#include <vector>

#include "femesh/core/types.hpp"

namespace femesh {

struct TriangleSurface {
  std::vector<Vec3> points;
  std::vector<Tri> triangles;

  Index num_points() const { return static_cast<Index>(points.size()); }
  Index num_triangles() const { return static_cast<Index>(triangles.size()); }
  Bounds bounds() const {
    Bounds b;
    for (const auto& p : points) b.add(p);
    return b;
  }
};

}  // namespace femesh
