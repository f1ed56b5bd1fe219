#include "femesh/io/iafemesh_blocks.hpp"

#include <gtest/gtest.h>

#include "femesh/blocks/check_block_structure.hpp"
#include "femesh/blocks/edge_chains.hpp"
#include "femesh/core/error.hpp"
#include "io_test_support.hpp"

namespace femesh {
namespace {

std::filesystem::path shared_blocks(const std::string& name) {
  return std::filesystem::path(FEMESH_SHARED_DATA) / "blocks" / name;
}

// Every chain's edges carry the same divisions.
bool chains_consistent(const BlockStructure& s) {
  for (const EdgeChain& c : edge_chains(s).chains) {
    for (const ChainEdge& e : c.edges) {
      if (s.seeds.at(e.edge).divisions != s.seeds.at(c.edges[0].edge).divisions) return false;
    }
  }
  return true;
}

class IoIaFemeshSeeded : public ::testing::TestWithParam<std::string> {};

TEST_P(IoIaFemeshSeeded, ImportsWithConsistentChainsAndRoundTrips) {
  const auto path = shared_blocks(GetParam());
  FEMESH_SKIP_IF_MISSING(path);
  const BlockStructure s = read_iafemesh_blocks(path);
  EXPECT_EQ(s.num_blocks(), 28);
  EXPECT_EQ(s.num_vertices(), 52);
  EXPECT_TRUE(chains_consistent(s));
  EXPECT_EQ(num_hexes(s), 13024);
  const auto d = check_block_structure(s);
  EXPECT_TRUE(is_valid(d)) << (d.empty() ? "" : d[0].item + ": " + d[0].message);
  // The blocks are right-handed, but the hand-modified file has 2 blocks
  // dragged inside out: the check warns about exactly those.
  int inverted = 0;
  for (const BlockId b : s.block_ids()) inverted += block_orientation(s.corners(b)) <= 0;
  EXPECT_EQ(inverted, GetParam() == "iafemesh_bbox2_modified.vtk" ? 2 : 0);

  test::TempDir dir;
  write_iafemesh_blocks(dir / "out.vtk", s);
  const BlockStructure back = read_iafemesh_blocks(dir / "out.vtk");
  ASSERT_EQ(back.num_blocks(), s.num_blocks());
  EXPECT_EQ(back.seeds, s.seeds);
  for (const BlockId b : s.block_ids()) {
    EXPECT_EQ(back.block(b), s.block(b));
    EXPECT_EQ(block_seeds(back, b).divisions, block_seeds(s, b).divisions);
  }
  // The file's seeds are written back as they were read.
  const std::string in = test::read_text(path), out = test::read_text(dir / "out.vtk");
  EXPECT_NE(out.find("Mesh_Seed 3 28 int"), std::string::npos);
  EXPECT_NE(out.find("5 4 8 5 4 8 11 4 5"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Files, IoIaFemeshSeeded,
                         ::testing::Values("iafemesh_bbox2_modified.vtk", "iafemesh_1P_4Box.vtk"),
                         [](const auto& info) {
                           return info.index == 0 ? std::string("bbox2_modified")
                                                  : std::string("P4Box");
                         });

TEST(IoIaFemesh, SeedlessFilesGetTheDefault) {
  for (const char* name : {"iafemesh_BBox2.vtk", "iafemesh_BBox6.vtk"}) {
    const auto path = shared_blocks(name);
    FEMESH_SKIP_IF_MISSING(path);
    const BlockStructure s = read_iafemesh_blocks(path, {.default_divisions = 5});
    EXPECT_GT(s.num_blocks(), 0) << name;
    for (const BlockId b : s.block_ids())
      EXPECT_EQ(block_seeds(s, b).divisions, (Divisions{5, 5, 5}));
    EXPECT_TRUE(is_valid(check_block_structure(s))) << name;
  }
}

TEST(IoIaFemesh, DuplicatedCoincidentPointsAreMerged) {
  test::TempDir dir;
  // Two unit cubes side by side, each with its own 8 points.
  std::string text =
      "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 16 float\n";
  for (int b = 0; b < 2; ++b) {
    for (const auto& c : hex::kCornerUvw) {
      text +=
          std::to_string(b + c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]) + "\n";
    }
  }
  text += "CELLS 2 18\n8 0 1 2 3 4 5 6 7\n8 8 9 10 11 12 13 14 15\nCELL_TYPES 2\n12\n12\n";
  test::write_text(dir / "dup.vtk", text);
  const BlockStructure s = read_iafemesh_blocks(dir / "dup.vtk");
  EXPECT_EQ(s.num_vertices(), 12);
  EXPECT_EQ(edge_chains(s).chains.size(), 4u);  // u of each block; shared v and w
  const BlockStructure apart = read_iafemesh_blocks(dir / "dup.vtk", {.merge_tolerance = 0});
  EXPECT_EQ(apart.num_vertices(), 16);
}

TEST(IoIaFemesh, BadFilesNameTheFile) {
  test::TempDir dir;
  test::write_text(dir / "bad.vtk", "not vtk\n");
  try {
    (void)read_iafemesh_blocks(dir / "bad.vtk");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), (dir / "bad.vtk").string());
  }
  EXPECT_THROW((void)read_iafemesh_blocks(dir / "missing.vtk"), InputError);
}

}  // namespace
}  // namespace femesh
