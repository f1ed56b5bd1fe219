// restore_validity: a hex flat on a plane (all 8 nodes on the surface, so no
// placement on it is valid) is made valid by letting nodes leave the surface,
// and the report says how far they went; a valid mesh is left alone.
#include <gtest/gtest.h>

#include "femesh/mesh/restore_validity.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"

namespace femesh {
namespace {

TriangleSurface big_square() {
  TriangleSurface s;
  s.points = {{-5, -5, 0}, {5, -5, 0}, {5, 5, 0}, {-5, 5, 0}};
  s.triangles = {{0, 1, 2}, {0, 2, 3}};
  return s;
}

HexMesh one_hex(double top_z) {
  HexMesh m;
  m.nodes = {{0, 0, 0},          {1, 0, 0},          {1, 1, 0},          {0, 1, 0},
             {0.25, 0.25, top_z}, {0.75, 0.25, top_z}, {0.75, 0.75, top_z}, {0.25, 0.75, top_z}};
  m.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  m.node_on_surface.assign(8, top_z == 0 ? 1 : 0);
  for (int n = 0; n < 4; ++n) m.node_on_surface[n] = 1;
  return m;
}

TEST(RestoreValidity, LiftsAHexFlatOnTheSurfaceAndSaysHowFar) {
  const TriangleSurface s = big_square();
  const ClosestPointIndex index(s);
  const SurfaceConstraint surface{s, index};
  HexMesh m = one_hex(0.0);
  const RestoreValidityReport r = restore_validity(m, surface, OptimizeOptions{});
  EXPECT_TRUE(r.ran);
  EXPECT_EQ(r.invalid_before, 1);
  EXPECT_EQ(r.invalid_after, 0);
  HexCorners x;
  for (int c = 0; c < 8; ++c) x[c] = m.nodes[c];
  EXPECT_GT(min_jacobian_bound(x), 0);
  EXPECT_GT(r.nodes_off_surface, 0);
  double off = 0;
  for (const Vec3& p : m.nodes) off = std::max(off, std::abs(p.z()));
  EXPECT_NEAR(r.max_off_surface, off, 1e-12);
}

TEST(RestoreValidity, LeavesAValidMeshAlone) {
  const TriangleSurface s = big_square();
  const ClosestPointIndex index(s);
  const SurfaceConstraint surface{s, index};
  HexMesh m = one_hex(0.5);
  const std::vector<Vec3> before = m.nodes;
  const RestoreValidityReport r = restore_validity(m, surface, OptimizeOptions{});
  EXPECT_FALSE(r.ran);
  EXPECT_EQ(r.invalid_after, 0);
  EXPECT_EQ(m.nodes, before);
}

}  // namespace
}  // namespace femesh
