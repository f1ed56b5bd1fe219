#include "femesh/mesh/block_grid.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "femesh/blocks/block_corners.hpp"
#include "femesh/mesh/node_adjacency.hpp"

namespace femesh {
namespace {

double corner_det(const std::vector<Vec3>& x, const Hex& h) {
  return (x[h[1]] - x[h[0]]).cross(x[h[3]] - x[h[0]]).dot(x[h[4]] - x[h[0]]);
}

BlockCorners unit_block() {
  BlockCorners c;
  for (int i = 0; i < 8; ++i) {
    for (int a = 0; a < 3; ++a) c[i][a] = hex::kCornerUvw[i][a];
  }
  return c;
}

TEST(MeshTrilinear, IsExactForATrilinearHex) {
  // A general (non-affine) trilinear hex: the map at (u,v,w) must equal the
  // explicit polynomial a0 + a1 u + a2 v + a3 w + a4 uv + a5 vw + a6 uw + a7 uvw.
  std::array<Vec3, 8> a;
  for (int i = 0; i < 8; ++i) a[i] = Vec3(0.3 * i, std::sin(i), 0.1 * i * i);
  auto poly = [&](double u, double v, double w) {
    return Vec3(a[0] + a[1] * u + a[2] * v + a[3] * w + a[4] * u * v + a[5] * v * w + a[6] * u * w +
                a[7] * u * v * w);
  };
  BlockCorners c;
  for (int i = 0; i < 8; ++i) {
    const auto& uvw = hex::kCornerUvw[i];
    c[i] = poly(uvw[0], uvw[1], uvw[2]);
  }
  for (double u : {0.0, 0.25, 0.7, 1.0}) {
    for (double v : {0.0, 0.5, 0.9}) {
      for (double w : {0.1, 0.6, 1.0}) {
        EXPECT_LT((trilinear_point(c, u, v, w) - poly(u, v, w)).norm(), 1e-12);
      }
    }
  }
}

TEST(MeshBlockGrid, HexesArePositiveForBothHandedness) {
  const BlockGrid g{{3, 2, 4}};
  BlockCorners right = unit_block();
  BlockCorners left = right;
  for (auto& p : left) p.x() = -p.x();  // mirrored: left-handed
  for (const BlockCorners* c : {&right, &left}) {
    std::vector<Vec3> x(g.num_nodes());
    for (Index k = 0; k < g.nk(); ++k)
      for (Index j = 0; j < g.nj(); ++j)
        for (Index i = 0; i < g.ni(); ++i)
          x[g.node(i, j, k)] = trilinear_point(*c, double(i) / 3, double(j) / 2, double(k) / 4);
    const bool flip = block_orientation(*c) < 0;
    EXPECT_EQ(flip, c == &left);
    for (Index k = 0; k < 4; ++k)
      for (Index j = 0; j < 2; ++j)
        for (Index i = 0; i < 3; ++i) {
          EXPECT_GT(corner_det(x, g.hex(i, j, k, flip)), 0);
          // Without the fix, the mirrored block's hexes are inverted.
          if (c == &left) EXPECT_LT(corner_det(x, g.hex(i, j, k, false)), 0);
        }
  }
}

TEST(MeshBlockGrid, BoundaryIsAClosedQuadSurface) {
  const BlockGrid g{{3, 2, 4}};
  const auto quads = g.boundary_quads();
  EXPECT_EQ(quads.size(), size_t(2 * (3 * 2 + 2 * 4 + 3 * 4)));
  // Every quad edge is used exactly twice, once in each direction (closed and
  // consistently oriented).
  std::map<std::pair<Index, Index>, int> directed;
  for (const auto& q : quads)
    for (int e = 0; e < 4; ++e) ++directed[{q[e], q[(e + 1) % 4]}];
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u);
  }
  std::set<Index> on_quads;
  for (const auto& q : quads) on_quads.insert(q.begin(), q.end());
  const auto nodes = g.boundary_nodes();
  EXPECT_EQ(std::set<Index>(nodes.begin(), nodes.end()), on_quads);
  EXPECT_EQ(nodes.size(), on_quads.size());
  // Corners of the block have 3 neighbours, edge nodes 4, face nodes 4.
  const NodeAdjacency adj = quad_edge_adjacency(g.num_nodes(), quads);
  EXPECT_EQ(adj.degree(g.node(0, 0, 0)), 3);
  EXPECT_EQ(adj.degree(g.node(1, 0, 0)), 4);
  EXPECT_EQ(adj.degree(g.node(1, 1, 0)), 4);
  EXPECT_EQ(adj.degree(g.node(1, 1, 1)), 0);  // interior
}

}  // namespace
}  // namespace femesh
