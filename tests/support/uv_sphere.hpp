// A closed UV sphere for tests: poles and n-1 rings of 2n points, outward
// oriented triangles. Coarse facets on purpose (smoothing and sliding tests
// need a surface whose facets show).
#pragma once

#include <cmath>
#include <numbers>

#include "femesh/surface/triangle_surface.hpp"

namespace femesh::test {

// A closed UV sphere of radius r.
inline TriangleSurface uv_sphere(double r, int n) {
  TriangleSurface s;
  s.points.push_back({0, 0, -r});
  for (int i = 1; i < n; ++i) {
    const double th = std::numbers::pi * i / n;
    for (int j = 0; j < 2 * n; ++j) {
      const double ph = std::numbers::pi * j / n;
      s.points.push_back(
          {r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), -r * std::cos(th)});
    }
  }
  s.points.push_back({0, 0, r});
  auto ring = [&](int i, int j) { return 1 + (i - 1) * 2 * n + (j % (2 * n)); };
  for (int j = 0; j < 2 * n; ++j) s.triangles.push_back({0, ring(1, j + 1), ring(1, j)});
  for (int i = 1; i < n - 1; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      s.triangles.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
      s.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  const Index top = static_cast<Index>(s.points.size() - 1);
  for (int j = 0; j < 2 * n; ++j) s.triangles.push_back({top, ring(n - 1, j), ring(n - 1, j + 1)});
  return s;
}

}  // namespace femesh::test
