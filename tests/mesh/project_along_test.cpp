// Projection along lines: the segment-surface crossing of RaySurfaceIndex
// against brute force, and project_nodes_along on a sphere (nodes land where
// their lines cross it, misses fall back to the closest point).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "femesh/mesh/project_nodes.hpp"
#include "femesh/mesh/ray_surface_index.hpp"
#include "support/icosphere.hpp"

namespace femesh {
namespace {

// Nearest crossing parameter of the segment with any triangle, by brute force (plane crossing
// inside the triangle by signed volumes).
double brute_first_t(const TriangleSurface& s, const Vec3& a, const Vec3& b) {
  double best = std::numeric_limits<double>::infinity();
  for (const Tri& t : s.triangles) {
    const Vec3 &p = s.points[t[0]], &q = s.points[t[1]], &r = s.points[t[2]];
    const Vec3 n = (q - p).cross(r - p);
    const double da = n.dot(a - p), db = n.dot(b - p);
    if (da * db > 0 || da == db) continue;
    const double u = da / (da - db);
    const Vec3 x = a + u * (b - a);
    const bool in = n.dot((q - p).cross(x - p)) >= 0 && n.dot((r - q).cross(x - q)) >= 0 &&
                    n.dot((p - r).cross(x - r)) >= 0;
    if (in) best = std::min(best, u);
  }
  return best;
}

TEST(RaySurfaceIndex, FindsTheNearestCrossingOfASegment) {
  const TriangleSurface s = test::make_icosphere(1.0, 3);
  const RaySurfaceIndex rays(s);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  int crossings = 0;
  for (int q = 0; q < 300; ++q) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const double expected = brute_first_t(s, a, b);
    const auto hit = rays.first_hit(a, b);
    if (!std::isfinite(expected)) {
      EXPECT_FALSE(hit) << q;
      continue;
    }
    ++crossings;
    ASSERT_TRUE(hit) << q;
    EXPECT_NEAR(hit->t, expected, 1e-9) << q;
    EXPECT_NEAR((hit->point - (a + expected * (b - a))).norm(), 0.0, 1e-9) << q;
  }
  EXPECT_GT(crossings, 100);
}

TEST(ProjectNodesAlong, LandsOnTheLineOrFallsBackToTheClosestPoint) {
  const TriangleSurface s = test::make_icosphere(1.0, 4);
  const RaySurfaceIndex rays(s);
  const ClosestPointIndex index(s);
  // A cube corner pulled to the centre crosses the sphere on the diagonal; a node whose line
  // ends before the sphere falls back to the closest point.
  std::vector<Vec3> nodes{Vec3(2, 2, 2), Vec3(3, 0.5, 0), Vec3(0, 0, 3)};
  const std::vector<Vec3> towards{Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, 2)};
  const Index missed = project_nodes_along(rays, index, {0, 1, 2}, towards, nodes);
  EXPECT_EQ(missed, 1);
  EXPECT_LT((nodes[0].normalized() - Vec3(1, 1, 1).normalized()).norm(), 1e-9);
  EXPECT_LT((nodes[1].normalized() - Vec3(3, 0.5, 0).normalized()).norm(), 1e-9);
  EXPECT_NEAR(nodes[0].norm(), 1.0, 0.01);
  EXPECT_LT((nodes[2] - index.closest(Vec3(0, 0, 3)).point).norm(), 1e-12);
}

}  // namespace
}  // namespace femesh
