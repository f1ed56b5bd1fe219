// Tests of check_hex_topology and boundary_quads on small meshes whose faces
// can be counted by hand.
#include "femesh/quality/check_hex_topology.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "femesh/core/error.hpp"
#include "support/structured_hex_grid.hpp"

namespace femesh {
namespace {

using test::structured_hex_grid;  // unit hexes, nodes numbered x fastest

Vec3 centroid(const HexMesh& m, const auto& corners) {
  Vec3 c = Vec3::Zero();
  for (Index n : corners) c += m.nodes[static_cast<size_t>(n)];
  return c / static_cast<double>(corners.size());
}

// Every boundary quad's normal (by Newell) points away from the mesh centre
// (the meshes here are convex).
void expect_outward(const HexMesh& m, const std::vector<std::array<Index, 4>>& quads) {
  Vec3 mesh_centre = Vec3::Zero();
  for (const Vec3& p : m.nodes) mesh_centre += p;
  mesh_centre /= static_cast<double>(m.nodes.size());
  for (const auto& q : quads) {
    Vec3 normal = Vec3::Zero();
    for (size_t i = 0; i < 4; ++i) {
      normal +=
          m.nodes[static_cast<size_t>(q[i])].cross(m.nodes[static_cast<size_t>(q[(i + 1) % 4])]);
    }
    EXPECT_GT(normal.dot(centroid(m, q) - mesh_centre), 0.0);
  }
}

TEST(QualityTopology, SingleHex) {
  const HexMesh m = structured_hex_grid(1, 1, 1);
  const HexTopologyReport r = check_hex_topology(m);
  EXPECT_EQ(r.num_faces, 6);
  EXPECT_EQ(r.num_boundary_faces, 6);
  EXPECT_EQ(r.num_faces_shared_by_more_than_two, 0);
  EXPECT_EQ(r.num_boundary_edges_not_shared_by_two, 0);
  EXPECT_EQ(r.num_unused_nodes, 0);
  EXPECT_EQ(r.num_duplicate_hexes, 0);
  EXPECT_TRUE(r.boundary_closed());
  const auto quads = boundary_quads(m);
  ASSERT_EQ(quads.size(), 6u);
  expect_outward(m, quads);
}

TEST(QualityTopology, TwoByTwoByTwoGrid) {
  const HexMesh m = structured_hex_grid(2, 2, 2);
  const HexTopologyReport r = check_hex_topology(m);
  EXPECT_EQ(r.num_faces, 36);  // 3 directions x 3 planes x 2 x 2
  EXPECT_EQ(r.num_boundary_faces, 24);
  EXPECT_EQ(r.num_faces_shared_by_more_than_two, 0);
  EXPECT_EQ(r.num_boundary_edges_not_shared_by_two, 0);
  EXPECT_EQ(r.num_unused_nodes, 0);
  EXPECT_EQ(r.num_duplicate_hexes, 0);
  EXPECT_TRUE(r.boundary_closed());
  const auto quads = boundary_quads(m);
  ASSERT_EQ(quads.size(), 24u);
  expect_outward(m, quads);
  // No boundary quad uses the centre node (1,1,1).
  const Index centre = 1 + 3 * (1 + 3 * 1);
  for (const auto& q : quads) EXPECT_EQ(std::count(q.begin(), q.end(), centre), 0);
}

TEST(QualityTopology, FaceSharedByThreeHexes) {
  HexMesh m = structured_hex_grid(1, 1, 2);  // two hexes sharing the face z = 1
  // A third hex on the shared face, with its own top nodes at z = 1.5.
  const Hex& lower = m.hexes[0];
  const auto base = static_cast<Index>(m.nodes.size());
  for (int c = 4; c < 8; ++c) {
    m.nodes.push_back(m.nodes[static_cast<size_t>(lower[static_cast<size_t>(c)])] +
                      Vec3(0, 0, 0.5));
  }
  m.hexes.push_back({lower[4], lower[5], lower[6], lower[7], base, base + 1, base + 2, base + 3});
  const HexTopologyReport r = check_hex_topology(m);
  EXPECT_EQ(r.num_faces_shared_by_more_than_two, 1);
  EXPECT_EQ(r.num_faces, 6 + 5 + 5);
  EXPECT_EQ(r.num_boundary_faces, 15);
  // The 4 edges of the shared face are used by 3 boundary quads each (one side
  // face of each hex).
  EXPECT_EQ(r.num_boundary_edges_not_shared_by_two, 4);
  EXPECT_FALSE(r.boundary_closed());
}

TEST(QualityTopology, DuplicateHexAndUnusedNode) {
  HexMesh m = structured_hex_grid(1, 1, 1);
  Hex rotated = m.hexes[0];
  std::rotate(rotated.begin(), rotated.begin() + 4, rotated.end());  // same nodes, other order
  m.hexes.push_back(rotated);
  m.nodes.emplace_back(5, 5, 5);
  const HexTopologyReport r = check_hex_topology(m);
  EXPECT_EQ(r.num_duplicate_hexes, 1);
  EXPECT_EQ(r.num_unused_nodes, 1);
  EXPECT_EQ(r.num_faces, 6);
  EXPECT_EQ(r.num_boundary_faces, 0);  // every face is used twice
  EXPECT_TRUE(boundary_quads(m).empty());
}

TEST(QualityTopology, HexesSharingOnlyAnEdge) {
  // Two hexes sharing only an edge: that boundary edge is used by 4 boundary quads.
  HexMesh m = structured_hex_grid(2, 2, 1);
  m.hexes.erase(m.hexes.begin() + 2);
  m.hexes.erase(m.hexes.begin() + 1);  // keep hexes (0,0) and (1,1)
  const HexTopologyReport r = check_hex_topology(m);
  EXPECT_EQ(r.num_boundary_faces, 12);
  EXPECT_EQ(r.num_boundary_edges_not_shared_by_two, 1);
  EXPECT_FALSE(r.boundary_closed());
}

TEST(QualityTopology, EmptyMesh) {
  const HexTopologyReport r = check_hex_topology(HexMesh{});
  EXPECT_EQ(r.num_faces, 0);
  EXPECT_TRUE(r.boundary_closed());
  EXPECT_TRUE(boundary_quads(HexMesh{}).empty());
}

TEST(QualityTopology, NodeIndexOutOfRangeThrows) {
  HexMesh m = structured_hex_grid(1, 1, 1);
  m.hexes[0][3] = 99;
  EXPECT_THROW(check_hex_topology(m), InputError);
  EXPECT_THROW(boundary_quads(m), InputError);
}

TEST(QualityTopology, ReportJson) {
  const nlohmann::json j = to_json(check_hex_topology(structured_hex_grid(2, 1, 1)));
  EXPECT_EQ(j["num_faces"], 11);
  EXPECT_EQ(j["num_boundary_faces"], 10);
  EXPECT_EQ(j["boundary_closed"], true);
}

}  // namespace
}  // namespace femesh
