#include "femesh/mesh/untangle_hexes.hpp"

#include <gtest/gtest.h>

#include "femesh/blocks/block_corners.hpp"
#include "femesh/mesh/block_grid.hpp"
#include "femesh/quality/hex_quality.hpp"

namespace femesh {
namespace {

// A structured n^3 grid of the unit cube as a HexMesh, boundary nodes marked.
HexMesh cube_grid(Index n) {
  const BlockGrid g{{n, n, n}};
  HexMesh m;
  m.nodes.resize(g.num_nodes());
  m.node_on_surface.assign(g.num_nodes(), 0);
  for (Index k = 0; k < g.nk(); ++k)
    for (Index j = 0; j < g.nj(); ++j)
      for (Index i = 0; i < g.ni(); ++i) {
        m.nodes[g.node(i, j, k)] = Vec3(i, j, k) / double(n);
        m.node_on_surface[g.node(i, j, k)] = g.on_boundary(i, j, k) ? 1 : 0;
      }
  for (Index k = 0; k < n; ++k)
    for (Index j = 0; j < n; ++j)
      for (Index i = 0; i < n; ++i) m.hexes.push_back(g.hex(i, j, k, false));
  return m;
}

Index num_invalid(const HexMesh& m) {
  return summarize_quality(compute_hex_quality(m.nodes, m.hexes)).num_nonpositive_jacobian;
}

TEST(MeshUntangle, RepairsFoldedInteriorNodes) {
  HexMesh m = cube_grid(8);
  const BlockGrid g{{8, 8, 8}};
  // Push interior nodes through their neighbours (element size 1/8): folds around each.
  m.nodes[g.node(1, 1, 1)] += Vec3(0.2, 0.18, 0.15);
  m.nodes[g.node(4, 4, 4)] -= Vec3(0.15, 0.15, 0.18);
  m.nodes[g.node(6, 2, 5)] += Vec3(-0.16, 0.16, 0.0);
  const Index before = num_invalid(m);
  ASSERT_GT(before, 0);
  const UntangleReport r = untangle_hexes(m, nullptr);
  EXPECT_EQ(r.num_inverted_before, before);
  EXPECT_EQ(r.num_inverted_after, 0);
  EXPECT_EQ(num_invalid(m), 0);
  // Boundary nodes without a surface are fixed.
  const HexMesh ref = cube_grid(8);
  for (Index n = 0; n < m.num_nodes(); ++n) {
    if (m.node_on_surface[n]) EXPECT_EQ(m.nodes[n], ref.nodes[n]);
  }
}

TEST(MeshUntangle, LeavesAValidMeshUntouched) {
  HexMesh m = cube_grid(3);
  m.nodes[13] += Vec3(0.05, -0.04, 0.03);  // distorted but valid
  const HexMesh before = m;
  const UntangleReport r = untangle_hexes(m, nullptr);
  EXPECT_EQ(r.num_inverted_before, 0);
  EXPECT_EQ(r.num_node_moves, 0);
  EXPECT_EQ(m.nodes, before.nodes);
}

TEST(MeshUntangle, SkipsMeshesFoldedEverywhere) {
  HexMesh m = cube_grid(3);
  for (auto& x : m.nodes) x.x() = -x.x();  // every hex inverted
  const HexMesh before = m;
  const UntangleReport r = untangle_hexes(m, nullptr);
  EXPECT_TRUE(r.skipped);
  EXPECT_EQ(r.num_inverted_after, m.num_hexes());
  EXPECT_EQ(m.nodes, before.nodes);
}

}  // namespace
}  // namespace femesh
