// The project description (`project show --json`, the editor's view of a
// project): ids, faces with their neighbours, chains, validity.
#include "femesh/project/project_description.hpp"

#include <gtest/gtest.h>

#include "../blocks/block_test_support.hpp"

namespace femesh {
namespace {

TEST(IoProjectDescription, DescribesTwoAdjacentBlocks) {
  ProjectFile p;
  p.surface = "bone.stl";
  p.scale = 1000;
  p.history = History(test::block_grid(2, 1, 1, 3));
  const nlohmann::json j = describe_project(p);
  EXPECT_EQ(j["surface"], "bone.stl");
  EXPECT_EQ(j["scale"], 1000);
  EXPECT_EQ(j["vertices"].size(), 12u);
  ASSERT_EQ(j["blocks"].size(), 2u);
  EXPECT_EQ(j["blocks"][1]["divisions"], nlohmann::json({3, 3, 3}));
  // 6 faces a block; block 0's u=1 face is block 1's u=0 face.
  ASSERT_EQ(j["faces"].size(), 12u);
  int exterior = 0;
  for (const auto& f : j["faces"]) {
    exterior += f["exterior"].get<bool>() ? 1 : 0;
    if (f["block"] == 0 && f["side"] == 1) EXPECT_EQ(f["neighbours"], nlohmann::json::array({1}));
    if (f["block"] == 1 && f["side"] == 0) EXPECT_EQ(f["neighbours"], nlohmann::json::array({0}));
  }
  EXPECT_EQ(exterior, 10);
  // Chains: each block's own u chain (4 edges), and the v and w chains that
  // the shared face ties together (6 edges each).
  ASSERT_EQ(j["chains"].size(), 4u);
  int edges = 0;
  for (const auto& c : j["chains"]) edges += c["num_edges"].get<int>();
  EXPECT_EQ(edges, 20);
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_EQ(j["hexes"], 2 * 27);
  EXPECT_EQ(j["history"]["cursor"], 0);
  EXPECT_FALSE(j["history"]["can_undo"].get<bool>());
}

TEST(IoProjectDescription, ReportsAStructureThatIsNotValid) {
  // Three blocks on one face: the check's error appears, the description still works.
  BlockStructure s = test::block_grid(1, 1, 1, 2);
  Block twin = s.block(BlockId{0});
  s.add_block(twin);
  s.add_block(twin);
  const nlohmann::json j = describe_block_structure(s);
  EXPECT_FALSE(j["valid"].get<bool>());
  ASSERT_FALSE(j["diagnostics"].empty());
  EXPECT_EQ(j["diagnostics"][0]["severity"], "error");
}

}  // namespace
}  // namespace femesh
