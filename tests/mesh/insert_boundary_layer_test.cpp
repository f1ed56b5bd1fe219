// The boundary layer (pillowing) on small structured grids: counts, the
// topology it promises (each hex touching the boundary has exactly one face
// on it, the boundary itself unchanged), orientation and provenance.
#include "femesh/mesh/insert_boundary_layer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "femesh/mesh/block_grid.hpp"
#include "femesh/core/element_faces.hpp"
#include "femesh/quality/check_hex_topology.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"

namespace femesh {
namespace {

// An I x J x K grid of unit cubes, block id 7, with the grid's provenance.
HexMesh grid(Index I, Index J, Index K) {
  const BlockGrid g{Divisions{I, J, K}};
  HexMesh m;
  for (Index k = 0; k <= K; ++k)
    for (Index j = 0; j <= J; ++j)
      for (Index i = 0; i <= I; ++i) m.nodes.push_back(Vec3(i, j, k));
  for (Index k = 0; k < K; ++k)
    for (Index j = 0; j < J; ++j)
      for (Index i = 0; i < I; ++i) {
        m.hexes.push_back(g.hex(i, j, k, false));
        m.hex_block.push_back(7);
        m.hex_ijk.push_back({i, j, k});
      }
  m.node_on_surface.assign(m.nodes.size(), 0);
  return m;
}

std::set<std::array<Index, 4>> sorted_quads(const std::vector<std::array<Index, 4>>& quads) {
  std::set<std::array<Index, 4>> s;
  for (auto q : quads) {
    std::sort(q.begin(), q.end());
    s.insert(q);
  }
  return s;
}

TEST(InsertBoundaryLayer, CountsTopologyAndOrientation) {
  const Index I = 3, J = 4, K = 2;
  HexMesh m = grid(I, J, K);
  const std::vector<Vec3> before = m.nodes;
  const auto quads_before = sorted_quads(boundary_quads(m));
  const Index N = m.num_nodes(), H = m.num_hexes();
  const BoundaryLayer layer = insert_boundary_layer(m);

  const Index boundary_nodes = N - (I - 1) * (J - 1) * (K - 1);
  const Index boundary_faces = 2 * (I * J + J * K + K * I);
  EXPECT_EQ(static_cast<Index>(layer.outer_nodes.size()), boundary_nodes);
  EXPECT_EQ(layer.first_copy, N);
  EXPECT_EQ(layer.first_hex, H);
  EXPECT_EQ(m.num_nodes(), N + boundary_nodes);
  EXPECT_EQ(m.num_hexes(), H + boundary_faces);
  ASSERT_EQ(m.hex_block.size(), m.hexes.size());
  ASSERT_EQ(m.hex_ijk.size(), m.hexes.size());
  ASSERT_EQ(m.node_on_surface.size(), m.nodes.size());
  for (Index q = 0; q < boundary_faces; ++q) {
    EXPECT_EQ(m.hex_block[H + q], 7);
    EXPECT_EQ(m.hex_ijk[H + q], m.hex_ijk[layer.base_hex[q]]);
  }

  // The boundary is the same quads on the same, unmoved nodes.
  EXPECT_EQ(sorted_quads(boundary_quads(m)), quads_before);
  for (Index n = 0; n < N; ++n) EXPECT_EQ(m.nodes[n], before[n]);
  // Conforming and closed.
  const HexTopologyReport t = check_hex_topology(m);
  EXPECT_EQ(t.num_faces_shared_by_more_than_two, 0);
  EXPECT_EQ(t.num_unused_nodes, 0);
  EXPECT_EQ(t.num_duplicate_hexes, 0);
  EXPECT_TRUE(t.boundary_closed());
  EXPECT_EQ(t.num_boundary_faces, boundary_faces);

  // Each hex with a node on the boundary has exactly one face there, and it is
  // a layer hex; the old hexes touch no boundary node.
  std::vector<int> faces_on(m.hexes.size(), 0);
  for (const ElementFace& f : boundary_element_faces(m.hexes)) ++faces_on[f.element];
  std::vector<std::uint8_t> on_boundary(m.nodes.size(), 0);
  for (Index n : layer.outer_nodes) on_boundary[n] = 1;
  for (Index h = 0; h < m.num_hexes(); ++h) {
    const bool touches = std::any_of(m.hexes[h].begin(), m.hexes[h].end(),
                                     [&](Index n) { return on_boundary[n] != 0; });
    if (h < H) {
      EXPECT_FALSE(touches) << "old hex " << h;
      EXPECT_EQ(faces_on[h], 0) << "old hex " << h;
    } else {
      EXPECT_TRUE(touches);
      EXPECT_EQ(faces_on[h], 1) << "layer hex " << h;
      for (int c = 4; c < 8; ++c) EXPECT_TRUE(on_boundary[m.hexes[h][c]]);  // S2 outside
      for (int c = 0; c < 4; ++c) EXPECT_FALSE(on_boundary[m.hexes[h][c]]);
    }
  }
  // No element inverted: valid everywhere (27 Bernstein coefficients).
  for (Index h = 0; h < m.num_hexes(); ++h) {
    HexCorners x;
    for (int c = 0; c < 8; ++c) x[c] = m.nodes[m.hexes[h][c]];
    EXPECT_GT(min_jacobian_bound(x), 0) << "hex " << h;
  }
  // Copies inside the grid: 0.6 of the way to their hexes' mean centroid,
  // so a face node's copy 0.3 inward along the face's normal.
  for (size_t k = 0; k < layer.outer_nodes.size(); ++k) {
    const Vec3& x = m.nodes[layer.first_copy + k];
    const Vec3& o = m.nodes[layer.outer_nodes[k]];
    EXPECT_TRUE((x.array() > 0).all() && (x.array() < Vec3(I, J, K).array()).all()) << k;
    EXPECT_LE((x - o).norm(), 0.3 * std::sqrt(3.0) + 1e-12);
    if (o == Vec3(1, 0, 1)) EXPECT_LT((x - Vec3(1, 0.3, 1)).norm(), 1e-12);
  }
}

// Along the vertex normals: a face node's copy thickness x its mean boundary
// edge inward, still valid.
TEST(InsertBoundaryLayer, NormalPlacementIsValidToo) {
  HexMesh m = grid(4, 3, 3);
  const BoundaryLayer layer = insert_boundary_layer(
      m, {.placement = LayerPlacement::normal, .thickness = 0.25, .normal_smoothing = 0});
  for (size_t k = 0; k < layer.outer_nodes.size(); ++k) {
    if (m.nodes[layer.outer_nodes[k]] == Vec3(2, 0, 1)) {
      EXPECT_LT((m.nodes[layer.first_copy + k] - Vec3(2, 0.25, 1)).norm(), 1e-12);
    }
  }
  for (const Hex& h : m.hexes) {
    HexCorners x;
    for (int c = 0; c < 8; ++c) x[c] = m.nodes[h[c]];
    EXPECT_GT(min_jacobian_bound(x), 0);
  }
}

// One hex alone: its 8 nodes all on the boundary, 6 layer hexes around a core.
TEST(InsertBoundaryLayer, SingleHexBecomesSevenValidHexes) {
  HexMesh m = grid(1, 1, 1);
  const BoundaryLayer layer = insert_boundary_layer(m);
  EXPECT_EQ(m.num_hexes(), 7);
  EXPECT_EQ(m.num_nodes(), 16);
  EXPECT_EQ(layer.outer_nodes.size(), 8u);
  for (const Hex& h : m.hexes) {
    HexCorners x;
    for (int c = 0; c < 8; ++c) x[c] = m.nodes[h[c]];
    EXPECT_GT(min_jacobian_bound(x), 0);
  }
  // The core is a smaller cube centred in the old one.
  Vec3 c = Vec3::Zero();
  for (Index n : m.hexes[0]) c += m.nodes[n] / 8.0;
  EXPECT_LT((c - Vec3(0.5, 0.5, 0.5)).norm(), 1e-12);
}

TEST(InsertBoundaryLayer, RejectsNodesOutOfRange) {
  HexMesh m = grid(1, 1, 1);
  m.hexes[0][3] = 99;
  EXPECT_ANY_THROW(insert_boundary_layer(m));
}

}  // namespace
}  // namespace femesh
