// The O-grid edit: a core and a layer of blocks, conforming and seeded.
#include <gtest/gtest.h>

#include "block_test_support.hpp"
#include "femesh/blocks/apply_edit.hpp"
#include "femesh/blocks/block_topology.hpp"
#include "femesh/blocks/blocks_json.hpp"
#include "femesh/blocks/check_block_structure.hpp"
#include "femesh/blocks/history.hpp"
#include "femesh/core/error.hpp"

namespace femesh {
namespace {

using test::block_grid;

Index num_exterior_faces(const BlockStructure& s) {
  Index n = 0;
  for (const TopologyFace& f : block_topology(s).faces) {
    EXPECT_LE(f.uses.size(), 2u);
    n += f.uses.size() == 1 ? 1 : 0;
  }
  return n;
}

// Every block right-handed, the check clean (no errors, no warnings).
void expect_clean(const BlockStructure& s) {
  const auto ds = check_block_structure(s);
  for (const Diagnostic& d : ds) ADD_FAILURE() << d.item << ": " << d.message;
  for (BlockId b : s.block_ids()) EXPECT_GT(block_orientation(s.corners(b)), 0) << item_name(b);
}

TEST(BlocksOGrid, OneBoxBecomesSevenBlocks) {
  const BlockStructure s = block_grid(1, 1, 1, 4);
  History h(s);
  h.apply(OGrid{{}, 0.5, std::nullopt, std::nullopt});
  const BlockStructure o = h.current();
  EXPECT_EQ(o.num_blocks(), 7);
  EXPECT_EQ(o.num_vertices(), 16);
  expect_clean(o);
  // The core keeps block 0's id and sits at 0.25 .. 0.75.
  for (VertexId v : o.block(BlockId{0}).vertices) {
    for (int a = 0; a < 3; ++a) {
      const double x = o.vertex(v).position[a];
      EXPECT_TRUE(std::abs(x - 0.25) < 1e-12 || std::abs(x - 0.75) < 1e-12) << x;
    }
  }
  // Only the layer's outer faces are exterior: the 6 faces of the box.
  EXPECT_EQ(num_exterior_faces(o), 6);
  // The core keeps 4 divisions a side; the layer's thickness 0.25 over the
  // element size 0.25 gives it 1.
  EXPECT_EQ(block_seeds(o, BlockId{0}).divisions, (Divisions{4, 4, 4}));
  EXPECT_EQ(num_hexes(o), 64 + 6 * 16);
  // Undo restores the box; the edit and the structure round-trip as JSON.
  const OGrid edit{{}, 0.5, std::nullopt, std::nullopt};
  EXPECT_EQ(edit_from_json(to_json(Edit{edit})), Edit{edit});
  EXPECT_EQ(block_structure_from_json(to_json(o)), o);
  h.undo();
  EXPECT_EQ(h.current(), s);
}

TEST(BlocksOGrid, ButterflyAroundAnAxisLeavesItsEndFacesOpen) {
  const BlockStructure o = apply(block_grid(1, 1, 1, 6), OGrid{{}, 0.4, 2, 3});
  EXPECT_EQ(o.num_blocks(), 5);
  EXPECT_EQ(o.num_vertices(), 16);
  expect_clean(o);
  // 4 layer faces outside, and both ends split into 5 faces.
  EXPECT_EQ(num_exterior_faces(o), 4 + 2 * 5);
  // The core shrinks across the axis only: its w range is still 0 .. 1.
  for (VertexId v : o.block(BlockId{0}).vertices) {
    const Vec3 x = o.vertex(v).position;
    EXPECT_TRUE(std::abs(x.z()) < 1e-12 || std::abs(x.z() - 1) < 1e-12);
    EXPECT_TRUE(std::abs(x.x() - 0.3) < 1e-12 || std::abs(x.x() - 0.7) < 1e-12);
  }
  EXPECT_EQ(num_hexes(o), 6 * 6 * 6 + 4 * 6 * 6 * 3);  // layer_divisions 3
}

TEST(BlocksOGrid, TwoSelectedBlocksShareOneLayer) {
  const BlockStructure s = block_grid(2, 1, 1, 2);
  const BlockStructure o = apply(s, OGrid{{}, 0.5, std::nullopt, std::nullopt});
  EXPECT_EQ(o.num_blocks(), 2 + 10);  // the region has 10 boundary faces
  expect_clean(o);
  EXPECT_EQ(num_exterior_faces(o), 10);
  // The two cores still share their face.
  const auto topo = block_topology(o);
  EXPECT_TRUE(topo.face_index.count(face_key(o.block(BlockId{0}), 1)));
  EXPECT_EQ(face_key(o.block(BlockId{0}), 1), face_key(o.block(BlockId{1}), 0));
}

TEST(BlocksOGrid, OneBlockOfTwoGetsALayerAgainstItsNeighbourToo) {
  const BlockStructure s = block_grid(2, 1, 1, 2);
  const BlockStructure o = apply(s, OGrid{{BlockId{1}}, 0.5, std::nullopt, std::nullopt});
  EXPECT_EQ(o.num_blocks(), 2 + 6);
  expect_clean(o);
  // Block 0 is untouched and meets the layer, not the core.
  EXPECT_EQ(o.block(BlockId{0}), s.block(BlockId{0}));
  EXPECT_EQ(num_exterior_faces(o), 6 + 5 - 1);  // block 0's 5 + the layer's 5 outer faces
}

TEST(BlocksOGrid, RefusesBadParameters) {
  const BlockStructure s = block_grid(1, 1, 1);
  EXPECT_THROW((void)apply(s, OGrid{{}, 1.0, std::nullopt, std::nullopt}), InputError);
  EXPECT_THROW((void)apply(s, OGrid{{}, 0.5, 3, std::nullopt}), InputError);
  EXPECT_THROW((void)apply(s, OGrid{{BlockId{0}, BlockId{0}}, 0.5, std::nullopt, std::nullopt}),
               InputError);
  EXPECT_THROW((void)apply(s, OGrid{{BlockId{5}}, 0.5, std::nullopt, std::nullopt}), InputError);
}

}  // namespace
}  // namespace femesh
