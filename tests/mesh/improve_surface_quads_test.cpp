// The max-min angle search of surface quads: it opens flat angles and folds,
// never lowers the worst corner, keeps nodes on the surface and the fixed
// ones put, and does not depend on the triangles' orientation or the thread
// count.
#include "femesh/mesh/improve_surface_quads.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>

#include "support/uv_sphere.hpp"

namespace femesh {
namespace {

using test::uv_sphere;
using Quads = std::vector<std::array<Index, 4>>;

// A 7 x 7 node patch around the north pole of a sphere of radius 10, wound
// outwards; the outer ring fixed, the 25 inner nodes in `inner`.
struct Patch {
  std::vector<Vec3> nodes;
  Quads quads;
  std::vector<Index> inner;
};

Patch pole_patch(const ClosestPointIndex& index) {
  Patch p;
  for (int j = 0; j < 7; ++j)
    for (int i = 0; i < 7; ++i) {
      p.nodes.push_back(index.closest(Vec3(-3 + i, -3 + j, 20)).point);
      if (i > 0 && i < 6 && j > 0 && j < 6) p.inner.push_back(7 * j + i);
    }
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i)
      p.quads.push_back({7 * j + i, 7 * j + i + 1, 7 * j + i + 8, 7 * j + i + 7});
  return p;
}

// The worst corner sine, signed by the sphere's outward normal: computed here
// independently of the library's (the corner's edges' cross product against
// the radial direction).
double worst_sine(const Patch& p) {
  double w = 1;
  for (const auto& q : p.quads)
    for (int k = 0; k < 4; ++k) {
      const Vec3 x = p.nodes[q[k]];
      const Vec3 a = p.nodes[q[(k + 1) % 4]] - x, b = p.nodes[q[(k + 3) % 4]] - x;
      w = std::min(w, a.cross(b).dot(x.normalized()) / (a.norm() * b.norm()));
    }
  return w;
}

TEST(MeshImproveSurfaceQuads, OpensFlatAnglesAndKeepsNodesOnTheSurface) {
  const TriangleSurface s = uv_sphere(10, 96);
  const ClosestPointIndex index(s);
  const SurfaceConstraint surface{s, index};
  Patch p = pole_patch(index);
  // Node (2, 3) pushed almost onto the edge between (3, 3) and (3, 4): the
  // corner there opens to nearly 180 degrees.
  p.nodes[7 * 3 + 2] = index.closest(Vec3(-0.05, 0.45, 20)).point;
  const double before = worst_sine(p);
  ASSERT_LT(before, 0.2);
  const std::vector<Vec3> start = p.nodes;
  const SurfaceQuadReport r = improve_surface_quads(surface, p.quads, p.inner, {}, p.nodes);
  EXPECT_GT(r.moves, 0);
  EXPECT_NEAR(r.min_before, before, 0.02);  // the library measures in the quads' planes
  EXPECT_GE(r.min_after, r.min_before);
  EXPECT_GT(worst_sine(p), 0.55);
  for (Index n = 0; n < static_cast<Index>(p.nodes.size()); ++n) {
    EXPECT_LT(index.closest(p.nodes[n]).distance_squared, 1e-20) << n;
    if (std::find(p.inner.begin(), p.inner.end(), n) == p.inner.end())
      EXPECT_EQ(p.nodes[n], start[n]) << "fixed node " << n << " moved";
  }
}

TEST(MeshImproveSurfaceQuads, UnfoldsAQuadFoldedOverOnTheSurface) {
  const TriangleSurface s = uv_sphere(10, 96);
  const ClosestPointIndex index(s);
  const SurfaceConstraint surface{s, index};
  Patch p = pole_patch(index);
  // Node (3, 3) pushed past its neighbour (4, 3): two quads turn over.
  p.nodes[7 * 3 + 3] = index.closest(Vec3(1.4, 0.1, 20)).point;
  ASSERT_LT(worst_sine(p), 0);
  const SurfaceQuadReport r = improve_surface_quads(surface, p.quads, p.inner, {}, p.nodes);
  EXPECT_LT(r.min_before, 0);
  EXPECT_GT(r.min_after, 0.5);
  EXPECT_GT(worst_sine(p), 0.5);
}

TEST(MeshImproveSurfaceQuads, IndependentOfTriangleOrientationAndThreads) {
  TriangleSurface s = uv_sphere(10, 96);
  const ClosestPointIndex index(s);
  Patch p = pole_patch(index);
  p.nodes[7 * 3 + 2] = index.closest(Vec3(-0.05, 0.45, 20)).point;
  p.nodes[7 * 2 + 4] = index.closest(Vec3(0.9, -0.9, 20)).point;
  Patch q = p, t = p;
  const SurfaceConstraint surface{s, index};
  improve_surface_quads(surface, p.quads, p.inner, {}, p.nodes);
  {
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    improve_surface_quads(surface, t.quads, t.inner, {}, t.nodes);
  }
  EXPECT_EQ(p.nodes, t.nodes);
  // The same sphere with every triangle turned over.
  TriangleSurface flipped = s;
  for (Tri& tri : flipped.triangles) std::swap(tri[1], tri[2]);
  const ClosestPointIndex flipped_index(flipped);
  const SurfaceConstraint flipped_surface{flipped, flipped_index};
  improve_surface_quads(flipped_surface, q.quads, q.inner, {}, q.nodes);
  for (size_t n = 0; n < p.nodes.size(); ++n) EXPECT_LT((p.nodes[n] - q.nodes[n]).norm(), 1e-9);
}

TEST(MeshImproveSurfaceQuads, LeavesGoodQuadsAndZeroSweepsAlone) {
  const TriangleSurface s = uv_sphere(10, 96);
  const ClosestPointIndex index(s);
  const SurfaceConstraint surface{s, index};
  Patch p = pole_patch(index);
  const std::vector<Vec3> start = p.nodes;
  // Every corner of the projected grid is near 90 degrees: nothing to search.
  SurfaceQuadReport r = improve_surface_quads(surface, p.quads, p.inner, {}, p.nodes);
  EXPECT_EQ(r.moves, 0);
  EXPECT_EQ(p.nodes, start);
  p.nodes[7 * 3 + 2] = index.closest(Vec3(-0.05, 0.45, 20)).point;
  const std::vector<Vec3> bent = p.nodes;
  r = improve_surface_quads(surface, p.quads, p.inner, {.sweeps = 0}, p.nodes);
  EXPECT_EQ(r.sweeps, 0);
  EXPECT_EQ(p.nodes, bent);
  EXPECT_EQ(r.min_after, r.min_before);
}

}  // namespace
}  // namespace femesh
