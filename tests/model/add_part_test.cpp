// Tests of add_part: offsets of a second part, whole-part sets, C3D20 mid-edge
// nodes shared between elements, and errors that leave the model unchanged.
#include "femesh/model/add_part.hpp"

#include <gtest/gtest.h>

#include <set>

#include "femesh/core/error.hpp"
#include "femesh/mesh/quadratic_hexes.hpp"
#include "support/structured_hex_grid.hpp"

namespace femesh {
namespace {

TEST(AddPart, SecondPartIsOffsetAndHasItsSets) {
  FeModel m;
  const HexMesh a = test::structured_hex_grid(2, 2, 2), b = test::structured_hex_grid(3, 1, 1);
  add_part(m, a, {.name = "a"});
  const AddedPart added = add_part(m, b, {.name = "b", .element_type = ElementType::C3D8I});
  ASSERT_EQ(added.part, 1);
  const FePart& p = m.parts[1];
  EXPECT_EQ(p.first_node, 27);
  EXPECT_EQ(p.first_element, 8);
  EXPECT_EQ(p.num_nodes, b.num_nodes());
  EXPECT_EQ(m.num_elements(), 11);
  EXPECT_EQ(p.element_type, ElementType::C3D8I);
  EXPECT_EQ(p.element_block, b.hex_block);
  for (size_t i = 0; i < 8; ++i) EXPECT_EQ(p.connectivity[i], b.hexes[0][i] + 27);
  std::set<std::string> names;
  for (const NodeSet& s : m.node_sets) names.insert(s.name);
  for (const ElementSet& s : m.element_sets) names.insert(s.name);
  for (const FeSurface& s : m.surfaces) names.insert(s.name);
  EXPECT_EQ(names,
            (std::set<std::string>{"a_nodes", "a_surface_nodes", "a_elements", "a_boundary",
                                   "b_nodes", "b_surface_nodes", "b_elements", "b_boundary"}));
  EXPECT_EQ(m.element_sets[1].elements.front(), 8);
  EXPECT_EQ(m.surfaces[1].faces.size(), 14u);  // 2 (3 + 3 + 1)
  EXPECT_EQ(m.surfaces[1].faces.front().element, 8);
}

TEST(AddPart, QuadraticPartSharesMidEdgeNodes) {
  FeModel m;
  const int n = 3;
  add_part(m, test::structured_hex_grid(n, n, n),
           {.name = "q", .element_type = ElementType::C3D20});
  const FePart& p = m.parts[0];
  const int corners = (n + 1) * (n + 1) * (n + 1), edges = 3 * n * (n + 1) * (n + 1);
  EXPECT_EQ(p.num_nodes, corners + edges);
  ASSERT_EQ(p.connectivity.size(), 20u * n * n * n);
  std::set<Index> mids;
  for (Index e = 0; e < p.num_elements; ++e) {
    const Index* c = p.connectivity.data() + 20 * e;
    for (int i = 0; i < 12; ++i) {
      const Vec3 expected =
          0.5 * (m.nodes[c[kHexEdgeCorners[i][0]]] + m.nodes[c[kHexEdgeCorners[i][1]]]);
      EXPECT_EQ(m.nodes[c[8 + i]], expected);
      mids.insert(c[8 + i]);
    }
  }
  EXPECT_EQ(static_cast<int>(mids.size()), edges);  // each edge's node shared, none missing
  // Surface nodes: the corners' and the boundary mid-edges'.
  const NodeSet& surface = m.node_sets[1];
  ASSERT_EQ(surface.name, "q_surface_nodes");
  const int boundary_corners = corners - (n - 1) * (n - 1) * (n - 1);
  const int interior_edges = 3 * n * (n - 1) * (n - 1);
  EXPECT_EQ(static_cast<int>(surface.nodes.size()), boundary_corners + edges - interior_edges);
}

TEST(AddPart, ErrorsLeaveTheModelUnchanged) {
  FeModel m;
  add_part(m, test::structured_hex_grid(1, 1, 1), {.name = "a"});
  EXPECT_THROW(add_part(m, test::structured_hex_grid(1, 1, 1), {.name = "a"}), InputError);
  EXPECT_THROW(add_part(m, test::structured_hex_grid(1, 1, 1), {.name = "1x"}), InputError);
  EXPECT_THROW(add_part(m, HexMesh{}, {.name = "empty"}), InputError);
  HexMesh bad = test::structured_hex_grid(1, 1, 1);
  bad.hexes[0][3] = 99;
  EXPECT_THROW(add_part(m, bad, {.name = "bad"}), InputError);
  EXPECT_EQ(m.parts.size(), 1u);
  EXPECT_EQ(m.num_nodes(), 8);
  EXPECT_EQ(m.node_sets.size(), 2u);
}

}  // namespace
}  // namespace femesh
