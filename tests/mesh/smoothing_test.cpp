// Surface and interior smoothing: nodes stay on the surface, edge nodes stay
// on their curve, spacing evens out, boundaries stay fixed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "femesh/core/error.hpp"
#include "femesh/mesh/equalize_edge_chain.hpp"
#include "femesh/mesh/smooth_interior_nodes.hpp"
#include "femesh/mesh/smooth_surface_nodes.hpp"

namespace femesh {
namespace {

// A closed UV sphere of radius r.
TriangleSurface uv_sphere(double r, int n) {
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

TEST(MeshEqualizeEdgeChain, EvensOutSpacingAlongACurveOnTheSurface) {
  const TriangleSurface s = uv_sphere(10, 64);
  const ClosestPointIndex index(s);
  // A chain on the equator, bunched towards one end.
  std::vector<Vec3> nodes;
  std::vector<Index> chain;
  for (int t = 0; t <= 10; ++t) {
    const double a = 0.5 * std::numbers::pi * std::pow(t / 10.0, 3);
    nodes.push_back(index.closest(Vec3(10 * std::cos(a), 10 * std::sin(a), 0)).point);
    chain.push_back(t);
  }
  const Vec3 first = nodes.front(), last = nodes.back();
  equalize_edge_chain(index, chain, 5, nodes);
  EXPECT_EQ(nodes.front(), first);
  EXPECT_EQ(nodes.back(), last);
  double lo = 1e9, hi = 0;
  for (int t = 0; t < 10; ++t) {
    const double len = (nodes[t + 1] - nodes[t]).norm();
    lo = std::min(lo, len);
    hi = std::max(hi, len);
    EXPECT_LT(std::abs(nodes[t].z()), 0.05);                     // on the equator
    EXPECT_LT(index.closest(nodes[t]).distance_squared, 1e-20);  // on the surface
  }
  EXPECT_LT(hi / lo, 1.05);
}

TEST(MeshSmoothSurfaceNodes, KeepsNodesOnTheSurfaceAndSpreadsThem) {
  const TriangleSurface s = uv_sphere(10, 48);
  const ClosestPointIndex index(s);
  const SurfaceConstraint surface{s, index};
  // A 5x5 patch near the north pole, squeezed towards one corner; the outer
  // ring is fixed, the 9 inner nodes smooth.
  std::vector<Vec3> nodes;
  std::vector<std::array<Index, 4>> quads;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      const double u = (i / 4.0), v = (j / 4.0);
      const bool inner = i > 0 && i < 4 && j > 0 && j < 4;
      const double su = inner ? u * u : u, sv = inner ? v * v : v;
      nodes.push_back(index.closest(Vec3(4 * su - 2, 4 * sv - 2, 12)).point);
    }
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      quads.push_back({j * 5 + i, j * 5 + i + 1, (j + 1) * 5 + i + 1, (j + 1) * 5 + i});
  std::vector<Index> inner;
  for (int j = 1; j < 4; ++j)
    for (int i = 1; i < 4; ++i) inner.push_back(j * 5 + i);
  const auto adjacency = quad_edge_adjacency(25, quads);
  const std::vector<Vec3> before = nodes;
  smooth_surface_nodes(surface, adjacency, inner, {.iterations = 200}, nodes);
  for (int n = 0; n < 25; ++n) {
    EXPECT_LT(index.closest(nodes[n]).distance_squared, 1e-20);
    const bool is_inner = std::find(inner.begin(), inner.end(), n) != inner.end();
    if (!is_inner) EXPECT_EQ(nodes[n], before[n]);
  }
  // The centre node ends near the patch's centre (the pole), not where it was squeezed.
  EXPECT_LT((nodes[12] - Vec3(0, 0, 10)).norm(), 0.2);
  EXPECT_GT((before[12] - Vec3(0, 0, 10)).norm(), 0.8);
  EXPECT_THROW(smooth_surface_nodes(surface, adjacency, inner, {.iterations = -1}, nodes),
               InputError);
}

TEST(MeshSmoothInteriorNodes, FixesTheBoundaryAndReachesTheHarmonicGrid) {
  // On a straight box, the harmonic grid is the uniform one.
  const BlockGrid g{{4, 5, 6}};
  std::vector<Vec3> x(g.num_nodes());
  for (Index k = 0; k < g.nk(); ++k)
    for (Index j = 0; j < g.nj(); ++j)
      for (Index i = 0; i < g.ni(); ++i) {
        const Vec3 exact(i / 4.0, j / 5.0, k / 6.0);
        x[g.node(i, j, k)] = g.on_boundary(i, j, k) ? exact : Vec3(0.5, 0.5, 0.5);
      }
  smooth_interior_nodes(g, 2000, x);
  for (Index k = 0; k < g.nk(); ++k)
    for (Index j = 0; j < g.nj(); ++j)
      for (Index i = 0; i < g.ni(); ++i)
        EXPECT_LT((x[g.node(i, j, k)] - Vec3(i / 4.0, j / 5.0, k / 6.0)).norm(), 1e-6);
}

}  // namespace
}  // namespace femesh
