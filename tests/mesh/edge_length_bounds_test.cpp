// The edge-length bounds the boundary layer's stages keep
// (mesh/edge_length_bounds.hpp): the optimizer's line search and guarded
// smoothing never make a bounded edge shorter than its bound (or than it was,
// if shorter), and without the bounds the same runs do shorten those edges,
// so the bound is what holds them.
#include "femesh/mesh/edge_length_bounds.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "femesh/core/error.hpp"
#include "femesh/core/hex_convention.hpp"
#include "femesh/mesh/guarded_smoothing.hpp"
#include "femesh/mesh/optimize_hexes.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"
#include "support/hex_validity.hpp"
#include "support/structured_hex_grid.hpp"

namespace femesh {
namespace {

// Every distinct edge of the mesh with both nodes inside (not on the grid's
// boundary), at `fraction` of its length now.
EdgeLengthBounds interior_edge_bounds(const HexMesh& mesh, double fraction) {
  std::set<std::array<Index, 2>> edges;
  for (const Hex& h : mesh.hexes)
    for (const auto& e : hex::kEdges) {
      const Index a = h[e[0]], b = h[e[1]];
      if (mesh.node_on_surface[a] || mesh.node_on_surface[b]) continue;
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  EdgeLengthBounds bounds;
  for (const auto& e : edges) {
    bounds.edges.push_back(e);
    bounds.min_length.push_back(fraction * (mesh.nodes[e[0]] - mesh.nodes[e[1]]).norm());
  }
  return bounds;
}

// The shortest bounded edge over its bound (< 1: a bound broken).
double worst_ratio(const HexMesh& mesh, const EdgeLengthBounds& b) {
  double worst = 1e300;
  for (size_t e = 0; e < b.edges.size(); ++e)
    worst = std::min(
        worst, (mesh.nodes[b.edges[e][0]] - mesh.nodes[b.edges[e][1]]).norm() / b.min_length[e]);
  return worst;
}

Index invalid_hexes(const HexMesh& mesh) { return test::num_not_proven_valid(mesh); }

HexMesh jittered() { return test::structured_hex_grid(5, 5, 5, {.jitter = 0.3, .seed = 7}); }

TEST(EdgeLengthBounds, TheOptimizerNeverShortensABoundedEdge) {
  // The jittered interior edges at 0.95 of their length: the optimizer,
  // evening them out, shortens the long ones unless bounded.
  HexMesh free_run = jittered();
  const EdgeLengthBounds bounds = interior_edge_bounds(free_run, 0.95);
  ASSERT_FALSE(bounds.empty());
  ASSERT_EQ(invalid_hexes(free_run), 0);
  const OptimizeOptions plain{.improve_below = 1.0, .improve_rings = -1};
  optimize_hexes(free_run, nullptr, {}, plain);
  EXPECT_LT(worst_ratio(free_run, bounds), 0.999) << "unbounded, some edge should shorten";

  HexMesh bounded = jittered();
  OptimizeOptions with = plain;
  with.edge_bounds = &bounds;
  const OptimizeReport r = optimize_hexes(bounded, nullptr, {}, with);
  EXPECT_GE(worst_ratio(bounded, bounds), 1.0 - 1e-9);
  EXPECT_EQ(invalid_hexes(bounded), 0);
  EXPECT_GE(r.min_scaled_jacobian_after, r.min_scaled_jacobian_before);
  EXPECT_GT(r.iterations, 0) << "the bounded run should still move nodes";
}

TEST(EdgeLengthBounds, GuardedSmoothingNeverShortensABoundedEdge) {
  HexMesh free_run = jittered();
  const EdgeLengthBounds bounds = interior_edge_bounds(free_run, 0.95);
  const GuardedSmoothOptions plain{.sweeps = 10, .search_below = 0.9};
  const GuardedSmoothReport u = guarded_smooth(free_run, nullptr, {}, plain);
  ASSERT_GT(u.moves, 0);
  EXPECT_LT(worst_ratio(free_run, bounds), 0.999) << "unbounded, some edge should shorten";

  HexMesh bounded = jittered();
  GuardedSmoothOptions with = plain;
  with.edge_bounds = &bounds;
  const GuardedSmoothReport r = guarded_smooth(bounded, nullptr, {}, with);
  EXPECT_GT(r.moves, 0);
  EXPECT_GE(worst_ratio(bounded, bounds), 1.0 - 1e-12);
  EXPECT_EQ(invalid_hexes(bounded), 0);
  EXPECT_GE(r.min_scaled_jacobian_after, r.min_scaled_jacobian_before);
}

TEST(EdgeLengthBounds, AnEdgeShorterThanItsBoundAtTheStartMayOnlyLengthen) {
  const HexMesh mesh = jittered();
  EdgeLengthBounds bounds = interior_edge_bounds(mesh, 1.0);
  bounds.min_length[0] *= 10;  // far above its length now
  const EdgeLengthGuard guard(bounds, mesh.nodes);
  const auto [a, b] = bounds.edges[0];
  EXPECT_TRUE(guard.admits(mesh.nodes, a));  // the start is never refused
  const Vec3 towards = mesh.nodes[a] + 0.1 * (mesh.nodes[b] - mesh.nodes[a]);
  const Vec3 away = mesh.nodes[a] - 0.1 * (mesh.nodes[b] - mesh.nodes[a]);
  EXPECT_FALSE(guard.admits_at(mesh.nodes, a, towards));
  // Away lengthens edge 0; the node's other bounded edges (at their length
  // exactly) may shorten, so only edge 0 is checked through a guard of it alone.
  EdgeLengthBounds one{.edges = {bounds.edges[0]}, .min_length = {bounds.min_length[0]}};
  const EdgeLengthGuard single(one, mesh.nodes);
  EXPECT_TRUE(single.admits_at(mesh.nodes, a, away));
  EXPECT_FALSE(single.admits_at(mesh.nodes, a, towards));
}

TEST(EdgeLengthBounds, ASubmeshSeesItsOwnEdgesRenumbered) {
  EdgeLengthBounds bounds{.edges = {{2, 5}, {5, 9}, {1, 3}}, .min_length = {1, 2, 3}};
  const EdgeLengthBounds sub = bounds_in_submesh(bounds, {2, 5, 7, 9}, 10);
  ASSERT_EQ(sub.edges.size(), 2u);
  EXPECT_EQ(sub.edges[0], (std::array<Index, 2>{0, 1}));
  EXPECT_EQ(sub.edges[1], (std::array<Index, 2>{1, 3}));
  EXPECT_EQ(sub.min_length, (std::vector<double>{1, 2}));
}

TEST(EdgeLengthBounds, ABadEdgeIsAnInputError) {
  const HexMesh mesh = jittered();
  EXPECT_THROW(
      EdgeLengthGuard(EdgeLengthBounds{.edges = {{0, 100000}}, .min_length = {1}}, mesh.nodes),
      InputError);
  EXPECT_THROW(EdgeLengthGuard(EdgeLengthBounds{.edges = {{0, 1}}, .min_length = {}}, mesh.nodes),
               InputError);
}

}  // namespace
}  // namespace femesh
