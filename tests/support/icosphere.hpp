// A sphere as a triangle surface for tests and benchmarks: an icosahedron
// subdivided `levels` times (20 * 4^levels triangles), its points projected on
// the sphere. Closed, manifold, outward oriented.
#pragma once

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "femesh/surface/triangle_surface.hpp"

namespace femesh::test {

// An icosahedron subdivided `levels` times, projected on the sphere.
inline TriangleSurface make_icosphere(double radius, int levels, Vec3 center = Vec3::Zero()) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleSurface s;
  s.points = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
              {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  s.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : s.points) p.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<Index, Index>, Index> middle;
    auto mid = [&](Index a, Index b) {
      const auto key = std::minmax(a, b);
      auto [it, inserted] = middle.try_emplace(key, s.num_points());
      if (inserted) s.points.push_back((s.points[a] + s.points[b]).normalized());
      return it->second;
    };
    std::vector<Tri> finer;
    for (const Tri& f : s.triangles) {
      const Index ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    s.triangles = std::move(finer);
  }
  for (auto& p : s.points) p = center + radius * p;
  return s;
}

}  // namespace femesh::test
