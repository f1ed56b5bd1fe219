#include <gtest/gtest.h>

#include <chrono>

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

// No vertex lies strictly inside an edge of a block it is not a corner of.
bool has_hanging_vertex(const BlockStructure& s) {
  for (const BlockId b : s.block_ids()) {
    for (int k = 0; k < 12; ++k) {
      const EdgeKey e = block_edge(s.block(b), k);
      const Vec3 p = s.vertex(e.a).position, q = s.vertex(e.b).position;
      for (const VertexId v : s.vertex_ids()) {
        if (v == e.a || v == e.b) continue;
        const Vec3 x = s.vertex(v).position;
        const double t = (x - p).dot(q - p) / (q - p).squaredNorm();
        if (t > 1e-9 && t < 1 - 1e-9 && (p + t * (q - p) - x).norm() < 1e-9) return true;
      }
    }
  }
  return false;
}

// apply -> check -> undo -> redo, and the edit's JSON round trip.
BlockStructure round_trip(const BlockStructure& s, const Edit& edit) {
  const BlockStructure before = s;
  History h(s);
  h.apply(edit);
  EXPECT_EQ(s, before);  // the input is untouched
  const BlockStructure after = h.current();
  EXPECT_TRUE(is_valid(check_block_structure(after))) << edit_type_name(edit);
  h.undo();
  EXPECT_EQ(h.current(), before);
  h.redo();
  EXPECT_EQ(h.current(), after);
  EXPECT_EQ(edit_from_json(to_json(edit)), edit) << to_json(edit).dump();
  EXPECT_EQ(block_structure_from_json(to_json(after)), after);
  EXPECT_EQ(history_from_json(to_json(h)), h);
  return after;
}

template <class F>
void expect_refused(const BlockStructure& s, const Edit& edit, const std::string& where, F&& more) {
  const BlockStructure before = s;
  try {
    (void)apply(s, edit);
    ADD_FAILURE() << edit_type_name(edit) << " was not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), where) << e.what();
    more(std::string(e.what()));
  }
  EXPECT_EQ(s, before);
}
void expect_refused(const BlockStructure& s, const Edit& edit, const std::string& where) {
  expect_refused(s, edit, where, [](const std::string&) {});
}

TEST(BlocksEdits, MoveVertexByAndToMovesEveryBlockUsingIt) {
  const BlockStructure s = block_grid(2, 1, 1);
  const VertexId shared = s.block(BlockId{0}).vertices[1];
  BlockStructure r = round_trip(s, MoveVertex{shared, Vec3(0.1, 0, 0), {}});
  EXPECT_EQ(r.corners(BlockId{0})[1], Vec3(1.1, 0, 0));
  EXPECT_EQ(r.corners(BlockId{1})[0], Vec3(1.1, 0, 0));
  r = round_trip(s, MoveVertex{shared, {}, Vec3(1, -0.2, 0)});
  EXPECT_EQ(r.vertex(shared).position, Vec3(1, -0.2, 0));
  expect_refused(s, MoveVertex{shared, {}, {}}, "move_vertex");
  expect_refused(s, MoveVertex{VertexId{40}, Vec3(1, 0, 0), {}}, "vertex 40");
}

TEST(BlocksEdits, MoveEdgeAndFace) {
  const BlockStructure s = block_grid(2, 1, 1);
  const Block& b0 = s.block(BlockId{0});
  BlockStructure r =
      round_trip(s, MoveEdge{EdgeKey{b0.vertices[6], b0.vertices[7]}, Vec3(0, 0, 0.5)});
  EXPECT_EQ(r.corners(BlockId{0})[6].z(), 1.5);
  r = round_trip(s, MoveFace{{BlockId{1}, 1}, Vec3(1, 0, 0)});  // u = 1 face of block 1
  EXPECT_EQ(r.corners(BlockId{1})[2].x(), 3.0);
  expect_refused(
      s, MoveEdge{EdgeKey{b0.vertices[0], b0.vertices[6]}, Vec3(1, 0, 0)},
      "edge " + std::to_string(b0.vertices[0].value) + "-" + std::to_string(b0.vertices[6].value));
  expect_refused(s, MoveFace{{BlockId{1}, 6}, Vec3(1, 0, 0)}, "block 1");
}

TEST(BlocksEdits, LockedVertexRefusesToMove) {
  const BlockStructure s = block_grid(1, 1, 1);
  const BlockStructure locked = round_trip(s, LockVertex{VertexId{3}});
  EXPECT_TRUE(locked.vertex(VertexId{3}).locked);
  expect_refused(locked, MoveVertex{VertexId{3}, Vec3(1, 0, 0), {}}, "vertex 3",
                 [](const std::string& m) { EXPECT_NE(m.find("locked"), std::string::npos); });
  expect_refused(locked, MoveFace{{BlockId{0}, 0}, Vec3(1, 0, 0)},
                 "vertex 3");  // face u=0 has corner 3
  const BlockStructure unlocked = round_trip(locked, UnlockVertex{VertexId{3}});
  EXPECT_EQ(unlocked, s);
  EXPECT_NO_THROW((void)apply(unlocked, MoveVertex{VertexId{3}, Vec3(0.1, 0, 0), {}}));
}

TEST(BlocksEdits, SplitOneOfTwoAdjacentBlocksYieldsFourBlocks) {
  const BlockStructure s = block_grid(2, 1, 1, 6);  // blocks side by side along u
  const BlockStructure r = round_trip(s, SplitBlock{BlockId{0}, 2, {}, 0.5});
  EXPECT_EQ(r.num_blocks(), 4);
  EXPECT_EQ(r.num_vertices(), 18);
  EXPECT_FALSE(has_hanging_vertex(r));
  EXPECT_TRUE(check_block_structure(r).empty());
  // The k chain of 6 became two of 3: the total is kept.
  EXPECT_EQ(num_hexes(s), num_hexes(r));
  for (const BlockId b : r.block_ids()) EXPECT_EQ(block_seeds(r, b).divisions[2], 3);
  int interior = 0;
  for (const auto& f : block_topology(r).faces) interior += f.uses.size() == 2;
  EXPECT_EQ(interior, 4);
}

TEST(BlocksEdits, SplitAcrossAnEdgeAtAParameter) {
  const BlockStructure s = block_grid(2, 2, 1, 10);
  const Block& b3 = s.block(BlockId{3});
  // Edge corner 1 -> corner 0 of block 3 runs along -u: t = 0.3 from corner 1 is u = 0.7.
  const BlockStructure r =
      round_trip(s, SplitBlock{BlockId{3}, {}, EdgeKey{b3.vertices[1], b3.vertices[0]}, 0.3});
  EXPECT_EQ(r.num_blocks(), 6);  // blocks 1 and 3 (the column at u in [1, 2]) split
  EXPECT_FALSE(has_hanging_vertex(r));
  EXPECT_NEAR(r.corners(BlockId{3})[1].x(), 1.7, 1e-12);
  EXPECT_EQ(block_seeds(r, BlockId{3}).divisions[0], 7);
  EXPECT_EQ(num_hexes(r), num_hexes(s));
  expect_refused(s, SplitBlock{BlockId{3}, {}, EdgeKey{VertexId{0}, VertexId{1}}, 0.5}, "block 3");
  expect_refused(s, SplitBlock{BlockId{3}, 0, {}, 1.0}, "block 3");
  expect_refused(s, SplitBlock{BlockId{9}, 0, {}, 0.5}, "block 9");
}

TEST(BlocksEdits, SplitPropagatesThroughAGrid) {
  const BlockStructure s = block_grid(3, 3, 3);
  const BlockStructure r = round_trip(s, SplitBlock{BlockId{13}, 1, {}, 0.5});
  EXPECT_EQ(r.num_blocks(), 36);  // the middle layer in j splits all 9 of its blocks
  EXPECT_FALSE(has_hanging_vertex(r));
}

TEST(BlocksEdits, ExtrudeThenDeleteRestoresTheStructure) {
  const BlockStructure s = block_grid(2, 1, 1, 4);
  const BlockStructure r = round_trip(s, ExtrudeFace{{BlockId{1}, 5}, 0.5});  // w = 1 face
  EXPECT_EQ(r.num_blocks(), 3);
  EXPECT_EQ(r.num_vertices(), 16);
  const BlockCorners c = r.corners(BlockId{2});
  EXPECT_EQ(c[4], Vec3(1, 0, 1.5));
  EXPECT_GT(block_orientation(c), 0);
  EXPECT_EQ(block_seeds(r, BlockId{2}).divisions, (Divisions{4, 4, 2}));
  EXPECT_EQ(round_trip(r, DeleteBlock{BlockId{2}}), s);
  expect_refused(s, ExtrudeFace{{BlockId{0}, 1}, 1.0}, "block 0",
                 [](const std::string& m) { EXPECT_NE(m.find("exterior"), std::string::npos); });
  expect_refused(s, ExtrudeFace{{BlockId{0}, 0}, -1.0}, "block 0");
}

TEST(BlocksEdits, DeleteKeepsOtherIds) {
  const BlockStructure s = block_grid(3, 1, 1);
  const BlockStructure r = round_trip(s, DeleteBlock{BlockId{0}});
  EXPECT_EQ(r.num_blocks(), 2);
  EXPECT_FALSE(r.has_block(BlockId{0}));
  EXPECT_EQ(r.block(BlockId{2}), s.block(BlockId{2}));
  EXPECT_EQ(r.num_vertices(), 12);
  expect_refused(r, DeleteBlock{BlockId{0}}, "block 0");
}

TEST(BlocksEdits, MirrorThenMergeIsConforming) {
  const BlockStructure s = block_grid(2, 1, 1, 3);
  BlockStructure graded = apply(s, SetGrading{BlockAxisChainRef{BlockId{0}, 1}, 2.0});
  const BlockStructure r = round_trip(graded, mirror_about_coordinate_plane({}, 0, 0.0));
  EXPECT_EQ(r.num_blocks(), 4);
  EXPECT_EQ(r.num_vertices(), 20);  // 12 + 8: the 4 vertices on x = 0 are shared
  EXPECT_TRUE(check_block_structure(r).empty());
  for (const BlockId b : r.block_ids()) EXPECT_GT(block_orientation(r.corners(b)), 0);
  int interior = 0;
  for (const auto& f : block_topology(r).faces) interior += f.uses.size() == 2;
  EXPECT_EQ(interior, 3);
  // Grading along v is kept on the mirrored side (v runs the same way).
  EXPECT_NEAR(block_seeds(r, BlockId{2}).grading[1], 2.0, 1e-12);
  // Mirroring only block 1 about x = 2 shares its face at x = 2.
  const BlockStructure r2 = round_trip(s, mirror_about_coordinate_plane({BlockId{1}}, 0, 2.0));
  EXPECT_EQ(r2.num_vertices(), 16);
  // Mirroring block 0 about x = 1 puts its image onto block 1: refused.
  expect_refused(s, mirror_about_coordinate_plane({BlockId{0}}, 0, 1.0), "mirror");
}

TEST(BlocksEdits, SetDivisionsOnAnEdgeAxisOrAll) {
  const BlockStructure s = block_grid(2, 2, 1, 4);
  const Block& b0 = s.block(BlockId{0});
  BlockStructure r =
      round_trip(s, SetDivisions{EdgeChainRef{EdgeKey{b0.vertices[0], b0.vertices[1]}}, 7, {}});
  EXPECT_EQ(block_seeds(r, BlockId{2}).divisions, (Divisions{7, 4, 4}));  // same column
  EXPECT_EQ(block_seeds(r, BlockId{1}).divisions, (Divisions{4, 4, 4}));
  r = round_trip(s, SetDivisions{BlockAxisChainRef{BlockId{3}, 2}, 2, {}});
  for (const BlockId b : r.block_ids()) EXPECT_EQ(block_seeds(r, b).divisions[2], 2);
  r = round_trip(s, SetDivisions{AllChains{}, {}, 0.3});
  for (const BlockId b : r.block_ids())
    EXPECT_EQ(block_seeds(r, b).divisions, (Divisions{4, 4, 4}));
  expect_refused(s, SetDivisions{AllChains{}, 0, {}}, "divisions");
  expect_refused(s, SetDivisions{BlockAxisChainRef{BlockId{0}, 3}, 2, {}}, "block 0");
  expect_refused(s, SetDivisions{EdgeChainRef{EdgeKey{VertexId{0}, VertexId{8}}}, 2, {}},
                 "edge 0-8");
}

TEST(BlocksEdits, SetGradingFollowsTheEdgeDirection) {
  const BlockStructure s = block_grid(2, 1, 1, 4);
  const Block& b1 = s.block(BlockId{1});
  // Along the edge corner 1 -> corner 0 of block 1: against u.
  const BlockStructure r =
      round_trip(s, SetGrading{EdgeChainRef{EdgeKey{b1.vertices[1], b1.vertices[0]}}, 4.0});
  EXPECT_NEAR(block_seeds(r, BlockId{1}).grading[0], 0.25, 1e-12);
  EXPECT_NEAR(block_seeds(r, BlockId{0}).grading[0], 1.0, 1e-12);  // another chain
  expect_refused(s, SetGrading{AllChains{}, 0.0}, "grading");
}

TEST(BlocksHistory, UndoRedoAndGestures) {
  History h(block_grid(1, 1, 1));
  EXPECT_FALSE(h.can_undo());
  EXPECT_THROW(h.undo(), InputError);
  h.apply(MoveVertex{VertexId{6}, Vec3(0.1, 0, 0), {}}, "drag-1");
  h.apply(MoveVertex{VertexId{6}, Vec3(0.1, 0, 0), {}}, "drag-1");
  h.apply(MoveVertex{VertexId{6}, Vec3(0.1, 0, 0), {}}, "drag-1");
  EXPECT_EQ(h.steps().size(), 1u);
  EXPECT_EQ(h.steps()[0].edits.size(), 3u);
  h.apply(LockVertex{VertexId{6}});
  EXPECT_EQ(h.steps().size(), 2u);
  EXPECT_THROW(h.apply(MoveVertex{VertexId{6}, Vec3(1, 0, 0), {}}), InputError);
  EXPECT_EQ(h.steps().size(), 2u);
  h.undo();
  h.undo();
  EXPECT_EQ(h.current(), block_grid(1, 1, 1));
  h.redo();
  EXPECT_NEAR(h.current().vertex(VertexId{6}).position.x(), 1.3, 1e-12);
  h.apply(DeleteBlock{BlockId{0}});  // truncates the redo of the lock
  EXPECT_FALSE(h.can_redo());
  EXPECT_EQ(h.steps().size(), 2u);
  EXPECT_EQ(history_from_json(to_json(h)), h);
}

TEST(BlocksJson, MalformedInputNamesTheField) {
  nlohmann::json j = to_json(block_grid(1, 1, 1));
  j["blocks"][0]["vertices"][3] = 42;
  try {
    (void)block_structure_from_json(j, "/blocks");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "#/blocks/blocks/0/vertices/3");
  }
  try {
    (void)edit_from_json(nlohmann::json{{"type", "spin"}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "#/type");
    EXPECT_NE(std::string(e.what()).find("split_block"), std::string::npos);
  }
  const Edit split =
      edit_from_json(nlohmann::json::parse(R"({"type":"split_block","block":3,"edge":[1,2]})"));
  EXPECT_EQ(std::get<SplitBlock>(split).t, 0.5);
  EXPECT_THROW((void)edit_from_json(
                   nlohmann::json::parse(R"({"type":"move_vertex","vertex":-1,"by":[0,0,0]})")),
               InputError);
  // A field the type does not take (here a misspelt "t") is refused, naming it.
  try {
    (void)edit_from_json(
        nlohmann::json::parse(R"({"type":"split_block","block":0,"axis":1,"tt":0.3})"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "#/tt");
    EXPECT_NE(std::string(e.what()).find("valid: type, block, axis, edge, t"), std::string::npos);
  }
}

TEST(BlocksEdits, ThousandBlocksApplyAndCheck) {
  const BlockStructure s = block_grid(10, 10, 10);
  const auto start = std::chrono::steady_clock::now();
  const BlockStructure r = apply(s, MoveVertex{VertexId{500}, Vec3(0.01, 0, 0), {}});
  const auto d = check_block_structure(r);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(is_valid(d));
  EXPECT_EQ(r.num_blocks(), 1000);
  std::printf("1000-block apply + check: %.1f ms\n", ms);
}

}  // namespace
}  // namespace femesh
