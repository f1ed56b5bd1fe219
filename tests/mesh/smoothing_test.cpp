// Surface and interior smoothing: nodes stay on the surface, edge nodes stay
// on their curve, spacing evens out, boundaries stay fixed.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "femesh/core/error.hpp"
#include "femesh/mesh/block_grid.hpp"
#include "femesh/mesh/equalize_edge_chain.hpp"
#include "femesh/mesh/harmonic_nodes.hpp"
#include "femesh/mesh/smooth_surface_nodes.hpp"
#include "support/uv_sphere.hpp"

namespace femesh {
namespace {

using test::uv_sphere;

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

// The nodes and hexes of a structured grid, as a mesh.
std::vector<Hex> grid_hexes(const BlockGrid& g) {
  std::vector<Hex> hexes;
  for (Index k = 0; k < g.div[2]; ++k)
    for (Index j = 0; j < g.div[1]; ++j)
      for (Index i = 0; i < g.div[0]; ++i) hexes.push_back(g.hex(i, j, k, false));
  return hexes;
}

TEST(MeshHarmonicNodes, FixesTheBoundaryAndReachesTheHarmonicGridInFewIterations) {
  // On a straight box, the harmonic grid is the uniform one.
  const BlockGrid g{{8, 10, 12}};
  std::vector<Vec3> x(g.num_nodes());
  std::vector<Index> inner;
  for (Index k = 0; k < g.nk(); ++k)
    for (Index j = 0; j < g.nj(); ++j)
      for (Index i = 0; i < g.ni(); ++i) {
        const Vec3 exact(i / 8.0, j / 10.0, k / 12.0);
        const bool boundary = g.on_boundary(i, j, k);
        x[g.node(i, j, k)] = boundary ? exact : Vec3(0.5, 0.5, 0.5);
        if (!boundary) inner.push_back(g.node(i, j, k));
      }
  const std::vector<Vec3> before = x;
  const NodeAdjacency adjacency = hex_edge_adjacency(g.num_nodes(), grid_hexes(g));
  const HarmonicReport report =
      harmonic_nodes(adjacency, inner, {.max_iterations = 500, .tolerance = 1e-12}, x);
  EXPECT_LE(report.relative_residual, 1e-12);
  // Conjugate gradients: O(n) iterations; Jacobi would need thousands here.
  EXPECT_LT(report.iterations, 80);
  for (Index k = 0; k < g.nk(); ++k)
    for (Index j = 0; j < g.nj(); ++j)
      for (Index i = 0; i < g.ni(); ++i) {
        const Index n = g.node(i, j, k);
        if (g.on_boundary(i, j, k)) {
          EXPECT_EQ(x[n], before[n]);
        } else {
          // Hex-edge neighbours of a uniform grid: 6 axis neighbours, mean = itself.
          EXPECT_LT((x[n] - Vec3(i / 8.0, j / 10.0, k / 12.0)).norm(), 1e-9);
        }
      }
  EXPECT_THROW(harmonic_nodes(adjacency, inner, {.max_iterations = -1}, x), InputError);
}

TEST(MeshSmoothing, IsBitForBitTheSameAtAnyThreadCount) {
  const TriangleSurface s = uv_sphere(10, 48);
  const ClosestPointIndex index(s);
  const SurfaceConstraint surface{s, index};
  const BlockGrid g{{6, 6, 6}};
  auto run = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    std::vector<Vec3> x(g.num_nodes());
    for (Index k = 0; k < g.nk(); ++k)
      for (Index j = 0; j < g.nj(); ++j)
        for (Index i = 0; i < g.ni(); ++i) x[g.node(i, j, k)] = Vec3(i - 3.1, j - 2.9, k - 3.0) * 3;
    const std::vector<Index> boundary = g.boundary_nodes();
    const NodeAdjacency quads = quad_edge_adjacency(g.num_nodes(), g.boundary_quads());
    smooth_surface_nodes(surface, quads, boundary, {}, x);
    std::vector<Index> inner;
    for (Index n = 0; n < g.num_nodes(); ++n)
      if (std::find(boundary.begin(), boundary.end(), n) == boundary.end()) inner.push_back(n);
    harmonic_nodes(hex_edge_adjacency(g.num_nodes(), grid_hexes(g)), inner, {}, x);
    return x;
  };
  const std::vector<Vec3> one = run(1), two = run(2);
  ASSERT_EQ(one.size(), two.size());
  for (size_t n = 0; n < one.size(); ++n) EXPECT_EQ(one[n], two[n]) << "node " << n;
}

}  // namespace
}  // namespace femesh
