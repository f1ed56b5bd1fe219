#include "femesh/surface/closest_point_index.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "femesh/surface/closest_point_on_triangle.hpp"
#include "femesh/surface/read_surface.hpp"
#include "surface_test_util.hpp"

namespace femesh {
namespace {

using testing_util::make_icosphere;
using testing_util::shared_data;

struct Brute {
  double distance_squared = std::numeric_limits<double>::infinity();
  Index triangle = -1;
};

Brute brute_force(const TriangleSurface& s, const Vec3& q) {
  Brute best;
  for (Index t = 0; t < s.num_triangles(); ++t) {
    const Tri& tri = s.triangles[t];
    const Vec3 p =
        closest_point_on_triangle(q, s.points[tri[0]], s.points[tri[1]], s.points[tri[2]]);
    const double d2 = (p - q).squaredNorm();
    if (d2 < best.distance_squared) best = {d2, t};
  }
  return best;
}

// Checks the index against brute force at every query.
void expect_matches_brute_force(const TriangleSurface& s, const std::vector<Vec3>& queries) {
  const ClosestPointIndex index(s);
  const double scale = s.bounds().diagonal();
  for (const Vec3& q : queries) {
    const ClosestPointIndex::Hit hit = index.closest(q);
    const Brute brute = brute_force(s, q);
    ASSERT_GE(hit.triangle, 0);
    EXPECT_NEAR(hit.distance_squared, brute.distance_squared, 1e-12 * scale * scale)
        << "query " << q.transpose();
    EXPECT_NEAR((hit.point - q).squaredNorm(), hit.distance_squared, 1e-12 * scale * scale);
    // The point lies on the triangle reported.
    const Tri& t = s.triangles[hit.triangle];
    const Vec3 on =
        closest_point_on_triangle(hit.point, s.points[t[0]], s.points[t[1]], s.points[t[2]]);
    EXPECT_LT((on - hit.point).norm(), 1e-9 * scale);
  }
}

std::vector<Vec3> random_points(std::mt19937& random, const Bounds& box, int n, double margin) {
  std::vector<Vec3> points;
  const Vec3 lo = box.min - Vec3::Constant(margin), hi = box.max + Vec3::Constant(margin);
  for (int i = 0; i < n; ++i) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = std::uniform_real_distribution<double>(lo[k], hi[k])(random);
    points.push_back(p);
  }
  return points;
}

TEST(SurfaceClosestPointOnTriangle, NoSampleOfTheTriangleIsCloser) {
  std::mt19937 random(1);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  auto random_vec = [&] { return Vec3(uniform(random), uniform(random), uniform(random)); };
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 a = random_vec(), b = random_vec(), c = random_vec();
    const Vec3 q = 2.0 * random_vec();
    const Vec3 p = closest_point_on_triangle(q, a, b, c);
    // p is in the triangle: its barycentric coordinates are in [0, 1].
    Eigen::Matrix<double, 3, 2> m;
    m << b - a, c - a;
    const Eigen::Vector2d vw = m.colPivHouseholderQr().solve(p - a);
    EXPECT_GE(vw.minCoeff(), -1e-9);
    EXPECT_LE(vw.sum(), 1.0 + 1e-9);
    EXPECT_LT((m * vw + a - p).norm(), 1e-9);
    // No point of a fine barycentric grid (edges and corners included) is closer.
    const double d = (q - p).norm();
    const int n = 40;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const Vec3 s = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
        ASSERT_GE((q - s).norm(), d - 1e-12) << "trial " << trial;
      }
    }
  }
}

TEST(SurfaceClosestPointOnTriangle, DegenerateTrianglesGiveTheNearestPointOfTheSegment) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);
  const Vec3 q(1.5, 1, 0);
  EXPECT_LT((closest_point_on_triangle(q, a, b, c) - Vec3(1.5, 0, 0)).norm(), 1e-15);
  EXPECT_LT((closest_point_on_triangle(q, c, a, b) - Vec3(1.5, 0, 0)).norm(), 1e-15);
  EXPECT_LT((closest_point_on_triangle(q, a, a, c) - Vec3(1.5, 0, 0)).norm(), 1e-15);
  EXPECT_LT((closest_point_on_triangle(Vec3(3, 1, 0), b, a, c) - c).norm(), 1e-15);
  EXPECT_EQ(closest_point_on_triangle(q, a, a, a), a);
}

TEST(SurfaceClosestPoint, EmptySurface) {
  const ClosestPointIndex index(TriangleSurface{});
  const ClosestPointIndex::Hit hit = index.closest(Vec3(1, 2, 3));
  EXPECT_EQ(hit.triangle, -1);
  EXPECT_EQ(hit.distance_squared, std::numeric_limits<double>::infinity());
  EXPECT_EQ(index.num_triangles(), 0);
  EXPECT_TRUE(closest_points(index, {}).empty());
}

TEST(SurfaceClosestPoint, SingleTriangle) {
  TriangleSurface s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  s.triangles = {{0, 1, 2}};
  const ClosestPointIndex index(s);
  EXPECT_EQ(index.num_triangles(), 1);
  const ClosestPointIndex::Hit above = index.closest(Vec3(0.25, 0.25, 2));
  EXPECT_EQ(above.triangle, 0);
  EXPECT_LT((above.point - Vec3(0.25, 0.25, 0)).norm(), 1e-15);
  EXPECT_NEAR(above.distance_squared, 4.0, 1e-15);
  const ClosestPointIndex::Hit beyond_edge = index.closest(Vec3(1, 1, 0));
  EXPECT_LT((beyond_edge.point - Vec3(0.5, 0.5, 0)).norm(), 1e-15);
  const ClosestPointIndex::Hit corner = index.closest(Vec3(-1, -1, -1));
  EXPECT_EQ(corner.point, Vec3(0, 0, 0));
  std::mt19937 random(2);
  expect_matches_brute_force(s, random_points(random, s.bounds(), 200, 1.0));
}

TEST(SurfaceClosestPoint, SphereMatchesBruteForce) {
  const TriangleSurface sphere = make_icosphere(10.0, 3, Vec3(100, 0, -50));
  std::mt19937 random(3);
  expect_matches_brute_force(sphere, random_points(random, sphere.bounds(), 500, 5.0));
  // Queries on the vertices are at distance zero.
  const ClosestPointIndex index(sphere);
  for (Index v = 0; v < sphere.num_points(); v += 37) {
    EXPECT_LT(index.closest(sphere.points[v]).distance_squared, 1e-24);
  }
}

TEST(SurfaceClosestPoint, RandomTriangleSoupsMatchBruteForce) {
  std::mt19937 random(4);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (const int num_triangles : {2, 5, 17, 100, 1000}) {
    TriangleSurface soup;
    for (int t = 0; t < num_triangles; ++t) {
      const Vec3 centre(uniform(random), uniform(random), uniform(random));
      const double size = 0.3 * uniform(random);
      const Index first = soup.num_points();
      for (int k = 0; k < 3; ++k) {
        soup.points.push_back(centre + size * Vec3(uniform(random) - 0.5, uniform(random) - 0.5,
                                                   uniform(random) - 0.5));
      }
      soup.triangles.push_back({first, first + 1, first + 2});
    }
    // One degenerate triangle too.
    soup.points.push_back({0.5, 0.5, 0.5});
    soup.triangles.push_back({0, 0, soup.num_points() - 1});
    expect_matches_brute_force(soup, random_points(random, soup.bounds(), 300, 0.5));
  }
}

TEST(SurfaceClosestPoint, BatchMatchesSingleQueries) {
  const TriangleSurface sphere = make_icosphere(1.0, 3);
  const ClosestPointIndex index(sphere);
  std::mt19937 random(5);
  const std::vector<Vec3> queries = random_points(random, sphere.bounds(), 5000, 0.5);
  const std::vector<ClosestPointIndex::Hit> hits = closest_points(index, queries);
  ASSERT_EQ(hits.size(), queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const ClosestPointIndex::Hit one = index.closest(queries[i]);
    EXPECT_EQ(hits[i].triangle, one.triangle);
    EXPECT_EQ(hits[i].distance_squared, one.distance_squared);
  }
}

TEST(SurfaceClosestPoint, SharedPhalanxMatchesBruteForce) {
  const auto path = shared_data("surfaces/phalanx_index_proximal.vtp");
  FEMESH_SKIP_IF_MISSING(path);
  const TriangleSurface s = read_surface(path, {.scale = 1000.0}).surface;
  std::mt19937 random(6);
  expect_matches_brute_force(s, random_points(random, s.bounds(), 300, 3.0));
}

}  // namespace
}  // namespace femesh

namespace femesh {
namespace {

// A hint (any triangle, near or far, or out of range) never changes the answer.
TEST(SurfaceClosestPoint, HintsGiveTheSameAnswer) {
  const TriangleSurface sphere = make_icosphere(1.0, 3);
  const ClosestPointIndex index(sphere);
  std::mt19937 random(6);
  const std::vector<Vec3> queries = random_points(random, sphere.bounds(), 3000, 0.5);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const ClosestPointIndex::Hit plain = index.closest(queries[i]);
    const Index far_hint = static_cast<Index>(random() % sphere.triangles.size());
    for (const Index hint : {plain.triangle, far_hint, Index{-1}, sphere.num_triangles() + 5}) {
      const ClosestPointIndex::Hit hinted = index.closest(queries[i], hint);
      EXPECT_NEAR(hinted.distance_squared, plain.distance_squared, 1e-15) << i << " hint " << hint;
      EXPECT_LT((hinted.point - plain.point).norm(), 1e-9) << i << " hint " << hint;
    }
  }
}

}  // namespace
}  // namespace femesh
