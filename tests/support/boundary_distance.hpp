// The largest distance from a mesh's surface nodes to a triangle surface, by
// brute force over every triangle: a check independent of the closest-point
// index the mesher uses. Cost O(#N #T) (parallel over nodes): for tests.
#pragma once

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/surface/closest_point_on_triangle.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh::test {

inline double max_boundary_distance(const HexMesh& mesh, const TriangleSurface& s) {
  std::vector<double> d(mesh.nodes.size(), 0.0);
  tbb::parallel_for(size_t{0}, mesh.nodes.size(), [&](size_t n) {
    if (!mesh.node_on_surface[n]) return;
    double best = std::numeric_limits<double>::infinity();
    for (const Tri& t : s.triangles) {
      const Vec3 c =
          closest_point_on_triangle(mesh.nodes[n], s.points[t[0]], s.points[t[1]], s.points[t[2]]);
      best = std::min(best, (c - mesh.nodes[n]).squaredNorm());
    }
    d[n] = std::sqrt(best);
  });
  return *std::max_element(d.begin(), d.end());
}

}  // namespace femesh::test
