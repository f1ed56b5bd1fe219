#include "femesh/surface/clean_surface.hpp"

#include <gtest/gtest.h>

#include <random>

#include "femesh/core/error.hpp"
#include "femesh/surface/diagnose_surface.hpp"
#include "surface_test_util.hpp"

namespace femesh {
namespace {

using Polygons = std::vector<std::vector<Index>>;

// Two triangles sharing the edge (1,0,0)-(0,1,0), each with its own copy of it;
// the copies are moved by `offset`. Diagonal of the box: sqrt(2).
CleanedSurface two_triangles_with_offset(double offset, const CleanSurfaceOptions& options = {}) {
  const std::vector<Vec3> points = {{0, 0, 0},          {1, 0, 0}, {0, 1, 0},
                                    {1 + offset, 0, 0}, {1, 1, 0}, {0, 1 + offset, 0}};
  return clean_surface(points, Polygons{{0, 1, 2}, {3, 4, 5}}, options);
}

TEST(SurfaceClean, WeldsWithinToleranceRelativeToDiagonal) {
  const double diagonal = std::sqrt(2.0);
  const CleanedSurface welded = two_triangles_with_offset(0.5e-9 * diagonal);
  EXPECT_EQ(welded.report.num_welded_points, 2);
  EXPECT_EQ(welded.surface.num_points(), 4);
  EXPECT_NEAR(welded.report.weld_tolerance, 1e-9 * diagonal, 1e-15);
  EXPECT_EQ(diagnose_surface(welded.surface).num_boundary_edges, 4);

  const CleanedSurface apart = two_triangles_with_offset(2e-9 * diagonal);
  EXPECT_EQ(apart.report.num_welded_points, 0);
  EXPECT_EQ(apart.surface.num_points(), 6);

  const CleanedSurface wider = two_triangles_with_offset(1e-4, {.weld_tolerance = 1e-3});
  EXPECT_EQ(wider.report.num_welded_points, 2);

  const CleanedSurface exact = two_triangles_with_offset(0.0, {.weld_tolerance = 0.0});
  EXPECT_EQ(exact.report.num_welded_points, 2);
}

TEST(SurfaceClean, WeldsAnStlStyleSoupBackToAClosedSurface) {
  const TriangleSurface sphere = testing_util::make_icosphere(3.0, 3, Vec3(100, 200, 300));
  std::vector<Vec3> points;
  Polygons polygons;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-1e-12, 1e-12);  // far below the tolerance
  for (const Tri& t : sphere.triangles) {
    std::vector<Index> polygon;
    for (const Index v : t) {
      polygon.push_back(static_cast<Index>(points.size()));
      points.push_back(sphere.points[v] + Vec3(jitter(random), jitter(random), jitter(random)));
    }
    polygons.push_back(polygon);
  }
  const CleanedSurface cleaned = clean_surface(points, polygons);
  EXPECT_EQ(cleaned.surface.num_points(), sphere.num_points());
  EXPECT_EQ(cleaned.surface.num_triangles(), sphere.num_triangles());
  const SurfaceDiagnosis d = diagnose_surface(cleaned.surface);
  EXPECT_TRUE(d.closed());
  EXPECT_TRUE(d.manifold());
  EXPECT_EQ(d.euler_characteristic, 2);
}

TEST(SurfaceClean, SplitsPolygonsIntoFans) {
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                    {2, 0, 0}, {3, 1, 0}, {2, 2, 0}};
  const CleanedSurface cleaned = clean_surface(points, Polygons{{0, 1, 2, 3}, {1, 4, 5, 6, 2}});
  EXPECT_EQ(cleaned.report.num_split_polygons, 2);
  EXPECT_EQ(cleaned.surface.num_triangles(), 2 + 3);
  EXPECT_NEAR(diagnose_surface(cleaned.surface).area, 1.0 + 2.5, 1e-12);
  const Tri first{0, 1, 2};
  EXPECT_EQ(cleaned.surface.triangles[0], first);  // orientation kept
}

TEST(SurfaceClean, DropsDegenerateDuplicateAndUnusedAndRenumbers) {
  const std::vector<Vec3> points = {{9, 9, 9},  // unused
                                    {0, 0, 0}, {1, 0, 0}, {0, 1, 0},
                                    {2, 0, 0}, {0, 0, 0}};  // coincides with point 1
  const Polygons polygons = {
      {1, 2, 3},  // kept
      {3, 1, 2},  // duplicate (rotated)
      {2, 1, 3},  // duplicate (flipped)
      {1, 2, 4},  // collinear: zero area
      {1, 5, 2},  // repeated corner after welding
      {1, 2},     // not a polygon
  };
  const CleanedSurface cleaned = clean_surface(points, polygons);
  EXPECT_EQ(cleaned.report.num_input_points, 6);
  EXPECT_EQ(cleaned.report.num_input_cells, 6);
  EXPECT_EQ(cleaned.report.num_welded_points, 1);
  EXPECT_EQ(cleaned.report.num_dropped_triangles, 5);
  ASSERT_EQ(cleaned.surface.num_triangles(), 1);
  ASSERT_EQ(cleaned.surface.num_points(), 3);
  const Tri only{0, 1, 2};
  EXPECT_EQ(cleaned.surface.triangles[0], only);
  EXPECT_EQ(cleaned.surface.points[0], Vec3(0, 0, 0));
  EXPECT_EQ(cleaned.surface.points[2], Vec3(0, 1, 0));
}

TEST(SurfaceClean, EmptyInput) {
  const CleanedSurface cleaned = clean_surface({}, {});
  EXPECT_EQ(cleaned.surface.num_points(), 0);
  EXPECT_EQ(cleaned.surface.num_triangles(), 0);
}

TEST(SurfaceClean, AllPointsCoincident) {
  const std::vector<Vec3> points(3, Vec3(1, 2, 3));
  const CleanedSurface cleaned = clean_surface(points, Polygons{{0, 1, 2}});
  EXPECT_EQ(cleaned.report.num_welded_points, 2);
  EXPECT_EQ(cleaned.surface.num_triangles(), 0);
}

TEST(SurfaceClean, BadInputThrows) {
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(clean_surface(points, Polygons{{0, 1, 3}}), InputError);
  EXPECT_THROW(clean_surface(points, Polygons{{0, 1, 2}}, {.weld_tolerance = -1.0}), InputError);
  std::vector<Vec3> nan_points = points;
  nan_points[1].y() = std::nan("");
  EXPECT_THROW(clean_surface(nan_points, Polygons{{0, 1, 2}}), InputError);
}

}  // namespace
}  // namespace femesh
