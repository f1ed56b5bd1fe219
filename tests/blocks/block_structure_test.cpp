#include <gtest/gtest.h>

#include "block_test_support.hpp"
#include "femesh/blocks/block_topology.hpp"
#include "femesh/blocks/check_block_structure.hpp"
#include "femesh/blocks/edge_chains.hpp"
#include "femesh/core/error.hpp"

namespace femesh {
namespace {

using test::block_grid;

TEST(BlocksStructure, UnknownIdsNameTheItem) {
  const BlockStructure s = block_grid(1, 1, 1);
  EXPECT_EQ(s.num_vertices(), 8);
  EXPECT_EQ(s.num_blocks(), 1);
  try {
    (void)s.block(BlockId{7});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "block 7");
    EXPECT_NE(std::string(e.what()).find("ids are 0..0"), std::string::npos);
  }
  EXPECT_THROW((void)s.vertex(VertexId{12}), InputError);
}

TEST(BlocksTopology, TwoBlocksShareOneFaceAndFourEdges) {
  const BlockStructure s = block_grid(2, 1, 1);
  const BlockTopology t = block_topology(s);
  EXPECT_EQ(t.edges.size(), 20u);
  EXPECT_EQ(t.faces.size(), 11u);
  int interior_faces = 0, shared_edges = 0;
  for (const auto& f : t.faces) interior_faces += f.uses.size() == 2;
  for (const auto& e : t.edges) shared_edges += e.uses.size() == 2;
  EXPECT_EQ(interior_faces, 1);
  EXPECT_EQ(shared_edges, 4);
}

TEST(BlocksEdgeChains, SingleBlockHasThreeChains) {
  const EdgeChains c = edge_chains(block_grid(1, 1, 1));
  ASSERT_EQ(c.chains.size(), 3u);
  for (const auto& chain : c.chains) {
    EXPECT_EQ(chain.edges.size(), 4u);
    EXPECT_TRUE(chain.orientable);
  }
}

// IA-FEMesh paper, Fig. 8 / Table 1: block 1's i-axis drives the i-axes of
// blocks 2, 3, 4; its j-axis drives blocks 2 and 3; its k-axis drives block 4.
// Blocks 2 and 3 are stacked on block 1 along k, block 4 sits beside block 1
// along j (an L shape).
TEST(BlocksEdgeChains, PaperFigure8ReproducesTable1) {
  BlockStructure s;
  std::map<std::tuple<int, int, int>, VertexId> ids;
  auto vertex = [&](int i, int j, int k) {
    auto [it, inserted] = ids.emplace(std::make_tuple(i, j, k), VertexId{});
    if (inserted) it->second = s.add_vertex(Vertex{Vec3(i, j, k), false});
    return it->second;
  };
  auto add = [&](int i, int j, int k) {
    Block b;
    for (int c = 0; c < 8; ++c) {
      const auto& uvw = hex::kCornerUvw[static_cast<size_t>(c)];
      b.vertices[static_cast<size_t>(c)] = vertex(i + uvw[0], j + uvw[1], k + uvw[2]);
    }
    return s.add_block(b);
  };
  const BlockId b1 = add(0, 0, 0), b2 = add(0, 0, 1), b3 = add(0, 0, 2), b4 = add(0, 1, 0);
  fill_chain_seeds(s, 3);
  const EdgeChains c = edge_chains(s);
  auto chain = [&](BlockId b, int axis) {
    return c.block_axis_chain[static_cast<size_t>(b.value)][static_cast<size_t>(axis)];
  };
  // Which blocks each of block 1's axes drives.
  auto driven = [&](int axis) {
    std::vector<BlockId> out;
    for (const BlockAxis& ba : c.chains[static_cast<size_t>(chain(b1, axis))].axes) {
      if (ba.block != b1) {
        EXPECT_EQ(ba.axis, axis);
        out.push_back(ba.block);
      }
    }
    return out;
  };
  EXPECT_EQ(driven(0), (std::vector<BlockId>{b2, b3, b4}));
  EXPECT_EQ(driven(1), (std::vector<BlockId>{b2, b3}));
  EXPECT_EQ(driven(2), (std::vector<BlockId>{b4}));
  // 3 + 2 + 3 independent chains: i; j of 1-3, j of 4; k of 1,4, k of 2, k of 3.
  EXPECT_EQ(c.chains.size(), 6u);
  EXPECT_TRUE(is_valid(check_block_structure(s)));
}

TEST(BlocksCheck, GridIsValidWithoutWarnings) {
  EXPECT_TRUE(check_block_structure(block_grid(3, 2, 2)).empty());
}

TEST(BlocksCheck, ReportsRepeatedAndUnknownVertices) {
  BlockStructure s = block_grid(1, 1, 1);
  s.blocks[0]->vertices[1] = s.blocks[0]->vertices[0];
  auto d = check_block_structure(s);
  ASSERT_FALSE(is_valid(d));
  EXPECT_EQ(d[0].item, "block 0");
  EXPECT_NE(d[0].message.find("more than once"), std::string::npos);
  s = block_grid(1, 1, 1);
  s.blocks[0]->vertices[1] = VertexId{99};
  d = check_block_structure(s);
  ASSERT_FALSE(is_valid(d));
  EXPECT_NE(d[0].message.find("unknown vertex 99"), std::string::npos);
}

TEST(BlocksCheck, FaceSharedByThreeBlocksIsAnError) {
  BlockStructure s = block_grid(2, 1, 1);
  const Block copy = *s.blocks[1];
  s.add_block(copy);  // a duplicate of block 1
  const auto d = check_block_structure(s);
  EXPECT_FALSE(is_valid(d));
  bool three = false;
  for (const auto& x : d)
    three = three || x.message.find("shared by 3 blocks") != std::string::npos;
  EXPECT_TRUE(three);
}

TEST(BlocksCheck, InconsistentOrientationIsAnErrorAndInversionAWarning) {
  BlockStructure s = block_grid(2, 1, 1);
  // Mirror block 1 in v (swap corners 0<->3, 1<->2, 4<->7, 5<->6): left-handed.
  Block& b = *s.blocks[1];
  std::swap(b.vertices[0], b.vertices[3]);
  std::swap(b.vertices[1], b.vertices[2]);
  std::swap(b.vertices[4], b.vertices[7]);
  std::swap(b.vertices[5], b.vertices[6]);
  const auto d = check_block_structure(s);
  bool inverted = false, oriented = false;
  for (const auto& x : d) {
    inverted = inverted || (x.severity == Severity::warning && x.item == "block 1" &&
                            x.message.find("inverted") != std::string::npos);
    oriented = oriented || (x.severity == Severity::error &&
                            x.message.find("oriented the same way") != std::string::npos);
  }
  EXPECT_TRUE(inverted);
  EXPECT_TRUE(oriented);
}

TEST(BlocksCheck, DistortedBlockIsAWarning) {
  BlockStructure s = block_grid(1, 1, 1);
  s.vertices[6]->position = Vec3(0.05, 0.05, 0.05) + Vec3(0, 0, 0.0);  // corner 6 near corner 0
  const auto d = check_block_structure(s);
  ASSERT_FALSE(d.empty());
  EXPECT_TRUE(is_valid(d));
  EXPECT_EQ(d[0].severity, Severity::warning);
}

TEST(BlocksCheck, ConflictingChainDivisionsAreAnError) {
  BlockStructure s = block_grid(2, 1, 1);
  s.seeds.begin()->second.divisions = 9;
  EXPECT_FALSE(is_valid(check_block_structure(s)));
}

}  // namespace
}  // namespace femesh
