#include "femesh/surface/diagnose_surface.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <numbers>

#include "femesh/surface/orient_outward.hpp"
#include "femesh/surface/signed_volume.hpp"
#include "surface_test_util.hpp"

namespace femesh {
namespace {

using testing_util::make_cube;
using testing_util::make_icosphere;

TriangleSurface merged(TriangleSurface a, const TriangleSurface& b) {
  const Index offset = a.num_points();
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (Tri t : b.triangles) {
    for (Index& v : t) v += offset;
    a.triangles.push_back(t);
  }
  return a;
}

TEST(SurfaceDiagnose, CubeIsClosedManifoldOutward) {
  const SurfaceDiagnosis d = diagnose_surface(make_cube(2.0, Vec3(5, 5, 5)));
  EXPECT_EQ(d.num_points, 8);
  EXPECT_EQ(d.num_triangles, 12);
  EXPECT_EQ(d.num_edges, 18);
  EXPECT_EQ(d.euler_characteristic, 2);
  EXPECT_EQ(d.num_components, 1);
  EXPECT_TRUE(d.closed());
  EXPECT_TRUE(d.manifold());
  EXPECT_TRUE(d.orientation_consistent);
  EXPECT_FALSE(d.inside_out);
  EXPECT_NEAR(d.signed_volume, 8.0, 1e-12);
  EXPECT_NEAR(d.enclosed_volume, 8.0, 1e-12);
  EXPECT_NEAR(d.area, 24.0, 1e-12);
  EXPECT_EQ(d.bounds.min, Vec3(5, 5, 5));
  EXPECT_EQ(d.bounds.max, Vec3(7, 7, 7));
  EXPECT_EQ(d.units_guess, "mm");  // largest extent 2
  EXPECT_TRUE(d.defects().empty());
}

TEST(SurfaceDiagnose, SphereVolumeAndAreaNearTheory) {
  const double r = 0.02;  // metres
  const SurfaceDiagnosis d = diagnose_surface(make_icosphere(r, 5, Vec3(1, -2, 3)));
  const double pi = std::numbers::pi;
  EXPECT_TRUE(d.closed());
  EXPECT_EQ(d.euler_characteristic, 2);
  EXPECT_NEAR(d.enclosed_volume, 4.0 / 3.0 * pi * r * r * r, 2e-3 * 4.0 / 3.0 * pi * r * r * r);
  EXPECT_NEAR(d.area, 4.0 * pi * r * r, 2e-3 * 4.0 * pi * r * r);
  EXPECT_EQ(d.units_guess, "m");
  EXPECT_FALSE(d.units_reason.empty());
}

TEST(SurfaceDiagnose, InsideOutAndOrientOutward) {
  TriangleSurface cube = make_cube();
  for (Tri& t : cube.triangles) std::swap(t[0], t[1]);
  SurfaceDiagnosis d = diagnose_surface(cube);
  EXPECT_TRUE(d.orientation_consistent);
  EXPECT_TRUE(d.inside_out);
  EXPECT_NEAR(d.signed_volume, -1.0, 1e-12);
  EXPECT_NEAR(d.enclosed_volume, 1.0, 1e-12);
  ASSERT_EQ(d.defects().size(), 1u);
  EXPECT_EQ(d.defects()[0].rfind("inside-out", 0), 0u);

  EXPECT_TRUE(orient_outward(cube));
  EXPECT_NEAR(signed_volume(cube), 1.0, 1e-12);
  EXPECT_FALSE(orient_outward(cube));  // already outward
  d = diagnose_surface(cube);
  EXPECT_FALSE(d.inside_out);
  EXPECT_TRUE(d.defects().empty());
}

TEST(SurfaceDiagnose, OneFlippedTriangleMakesThreeInconsistentEdges) {
  TriangleSurface cube = make_cube();
  std::swap(cube.triangles[4][1], cube.triangles[4][2]);
  const SurfaceDiagnosis d = diagnose_surface(cube);
  EXPECT_EQ(d.num_inconsistent_edges, 3);
  EXPECT_FALSE(d.orientation_consistent);
  EXPECT_FALSE(d.inside_out);
  ASSERT_EQ(d.defects().size(), 1u);
  EXPECT_EQ(d.defects()[0],
            "inconsistent orientation: 3 edges traversed in the same direction by both of its "
            "triangles");
}

TEST(SurfaceDiagnose, MissingTriangleIsAThreeEdgeHole) {
  TriangleSurface cube = make_cube();
  cube.triangles.pop_back();
  const SurfaceDiagnosis d = diagnose_surface(cube);
  EXPECT_FALSE(d.closed());
  EXPECT_EQ(d.num_boundary_edges, 3);
  EXPECT_EQ(d.num_boundary_loops, 1);
  EXPECT_FALSE(d.inside_out);
  ASSERT_EQ(d.defects().size(), 1u);
  EXPECT_EQ(d.defects()[0], "open surface: 3 boundary edges in 1 loop");
}

TEST(SurfaceDiagnose, TwoSeparateHolesAreTwoLoops) {
  TriangleSurface sphere = make_icosphere(1.0, 2);
  const Tri first = sphere.triangles.front();
  const auto apart =
      std::find_if(sphere.triangles.begin() + 1, sphere.triangles.end(), [&](const Tri& t) {
        for (const Index v : t)
          if (std::find(first.begin(), first.end(), v) != first.end()) return false;
        return true;
      });
  ASSERT_NE(apart, sphere.triangles.end());
  sphere.triangles.erase(apart);
  sphere.triangles.erase(sphere.triangles.begin());
  const SurfaceDiagnosis d = diagnose_surface(sphere);
  EXPECT_EQ(d.num_boundary_edges, 6);
  EXPECT_EQ(d.num_boundary_loops, 2);
  EXPECT_EQ(d.defects()[0], "open surface: 6 boundary edges in 2 loops");
}

TEST(SurfaceDiagnose, NonManifoldEdgeAndVertex) {
  TriangleSurface fin;
  fin.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fin.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};  // three triangles on edge 0-1
  SurfaceDiagnosis d = diagnose_surface(fin);
  EXPECT_EQ(d.num_nonmanifold_edges, 1);
  EXPECT_FALSE(d.manifold());

  TriangleSurface bowtie;
  bowtie.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  bowtie.triangles = {{0, 1, 2}, {0, 3, 4}};
  d = diagnose_surface(bowtie);
  EXPECT_EQ(d.num_nonmanifold_edges, 0);
  EXPECT_EQ(d.num_nonmanifold_vertices, 1);
  EXPECT_EQ(d.num_components, 2);
  EXPECT_FALSE(d.manifold());
}

TEST(SurfaceDiagnose, TwoCubesAreTwoComponents) {
  const SurfaceDiagnosis d = diagnose_surface(merged(make_cube(), make_cube(1.0, Vec3(3, 0, 0))));
  EXPECT_EQ(d.num_components, 2);
  EXPECT_TRUE(d.closed());
  EXPECT_EQ(d.euler_characteristic, 4);
  EXPECT_NEAR(d.enclosed_volume, 2.0, 1e-12);
  ASSERT_EQ(d.defects().size(), 1u);
  EXPECT_EQ(d.defects()[0], "several components: 2 separate pieces instead of one surface");
}

TEST(SurfaceDiagnose, DegenerateTriangleCounted) {
  TriangleSurface cube = make_cube();
  cube.points.push_back({0.5, 0, 0});
  cube.triangles.push_back({0, 1, 8});  // collinear
  EXPECT_EQ(diagnose_surface(cube).num_degenerate_triangles, 1);
}

TEST(SurfaceDiagnose, EmptySurface) {
  const SurfaceDiagnosis d = diagnose_surface({});
  EXPECT_FALSE(d.closed());
  EXPECT_EQ(d.units_guess, "");
  ASSERT_EQ(d.defects().size(), 1u);
  EXPECT_EQ(d.defects()[0], "empty surface: no triangles");
  EXPECT_TRUE(to_json(d)["bounds"].is_null());
}

TEST(SurfaceDiagnose, Json) {
  TriangleSurface cube = make_cube(10.0);
  cube.triangles.pop_back();
  const nlohmann::json j = to_json(diagnose_surface(cube));
  EXPECT_EQ(j["num_triangles"], 11);
  EXPECT_EQ(j["num_boundary_edges"], 3);
  EXPECT_EQ(j["closed"], false);
  EXPECT_EQ(j["manifold"], true);
  EXPECT_EQ(j["units_guess"], "mm");
  EXPECT_EQ(j["bounds"]["max"][0], 10.0);
  ASSERT_EQ(j["defects"].size(), 1u);
  EXPECT_EQ(j["defects"][0], "open surface: 3 boundary edges in 1 loop");
}

}  // namespace
}  // namespace femesh
