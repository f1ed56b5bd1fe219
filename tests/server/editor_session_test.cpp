// EditorSession: every edit through the session equals the library's
// History::apply (in memory and in the saved file), undo / redo, gestures,
// failures that change nothing, the build cache, save and load under the root.
#include "femesh/server/editor_session.hpp"

#include <gtest/gtest.h>

#include <set>

#include "femesh/blocks/blocks_json.hpp"
#include "femesh/core/error.hpp"
#include "server_test_support.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::read_bytes;
using test::ServerTempDir;

// The file write_project writes for p.
std::string file_bytes_of(const ProjectFile& p, const fs::path& dir) {
  const fs::path f = dir / "expected.femesh.json";
  write_project(f, p);
  std::string bytes = read_bytes(f);
  fs::remove(f);
  return bytes;
}

TEST(ServerSession, EachEditEqualsHistoryApplyInMemoryAndFile) {
  ServerTempDir dir;
  const fs::path file = test::write_block_project(dir.root());
  EditorSession session(file);
  ProjectFile expected = read_project(file);
  std::set<std::string> applied;
  for (const json& j : test::edits_of_every_type()) {
    const Edit e = edit_from_json(j);
    bool library_ok = true;
    try {
      expected.history.apply(e);
    } catch (const InputError&) {
      library_ok = false;
    }
    bool session_ok = true;
    try {
      const SessionChange c = session.apply(j);
      EXPECT_EQ(c.action, j["type"]);
      EXPECT_EQ(c.blocks, expected.blocks());
    } catch (const InputError&) {
      session_ok = false;
    }
    EXPECT_EQ(session_ok, library_ok) << j.dump();
    if (library_ok) applied.insert(j["type"].get<std::string>());
    EXPECT_EQ(session.project(), expected) << j.dump();
    EXPECT_EQ(read_project(file), expected) << j.dump();
    EXPECT_EQ(read_bytes(file), file_bytes_of(expected, dir.outside())) << j.dump();
  }
  // Every edit type was really applied, not only refused alike.
  for (const char* type :
       {"move_vertex", "move_edge", "move_face", "lock_vertex", "unlock_vertex", "split_block",
        "extrude_face", "delete_block", "mirror", "ogrid", "set_divisions", "set_grading"}) {
    EXPECT_TRUE(applied.count(type)) << type << " was refused";
  }
  EXPECT_EQ(session.revision(), applied.size() + 2);  // two types appear twice
}

TEST(ServerSession, UndoRedoEqualHistoryAndAreSaved) {
  ServerTempDir dir;
  const fs::path file = test::write_block_project(dir.root());
  EditorSession session(file);
  ProjectFile expected = read_project(file);
  const auto edits = test::edits_of_every_type();
  for (int i = 0; i < 3; ++i) {
    session.apply(edits[i]);
    expected.history.apply(edit_from_json(edits[i]));
  }
  SessionChange c = session.undo();
  expected.history.undo();
  EXPECT_EQ(c.action, "undo");
  EXPECT_EQ(c.cursor, 2u);
  EXPECT_TRUE(c.can_redo);
  EXPECT_EQ(read_project(file), expected);
  session.undo();
  expected.history.undo();
  c = session.redo();
  expected.history.redo();
  EXPECT_EQ(c.action, "redo");
  EXPECT_EQ(session.project(), expected);
  EXPECT_EQ(read_bytes(file), file_bytes_of(expected, dir.outside()));
  // Undo to the start, then one more: refused, nothing changed.
  session.undo();
  session.undo();
  const std::string before = read_bytes(file);
  const std::uint64_t revision = session.revision();
  EXPECT_THROW(session.undo(), InputError);
  EXPECT_EQ(read_bytes(file), before);
  EXPECT_EQ(session.revision(), revision);
}

TEST(ServerSession, FailedEditsLeaveMemoryAndFileByteIdentical) {
  ServerTempDir dir;
  const fs::path file = test::write_block_project(dir.root());
  EditorSession session(file);
  session.apply(json{{"type", "lock_vertex"}, {"vertex", 3}});
  const std::string bytes = read_bytes(file);
  const ProjectFile project = session.project();
  const std::uint64_t revision = session.revision();
  const std::vector<std::pair<json, std::string>> bad = {
      {json{{"type", "move_vertex"}, {"vertex", 40}, {"by", {1, 0, 0}}}, "vertex 40"},
      {json{{"type", "move_vertex"}, {"vertex", 3}, {"by", {1, 0, 0}}}, "vertex 3"},
      {json{{"type", "warp_block"}, {"block", 0}}, "edit#/type"},
      {json{{"type", "split_block"}, {"block", 0}, {"axis", 7}}, ""},
      {json{{"type", "move_vertex"}, {"vertex", "zero"}, {"by", {1, 0, 0}}}, "edit#/vertex"},
      {json::array({1, 2}), "edit"},
  };
  for (const auto& [edit, where] : bad) {
    try {
      session.apply(edit);
      ADD_FAILURE() << edit.dump() << " was applied";
    } catch (const InputError& e) {
      if (!where.empty()) EXPECT_EQ(e.where().substr(0, where.size()), where) << e.what();
    }
    EXPECT_EQ(read_bytes(file), bytes) << edit.dump();
    EXPECT_EQ(session.project(), project) << edit.dump();
    EXPECT_EQ(session.revision(), revision);
  }
  EXPECT_THROW(session.apply(json{{"type", "lock_vertex"}, {"vertex", 1}}, "", "femur"),
               InputError);
  EXPECT_EQ(read_bytes(file), bytes);
}

TEST(ServerSession, AFailedSaveRollsTheEditBack) {
  ServerTempDir dir;
  const fs::path file = test::write_block_project(dir.root());
  EditorSession session(file);
  const ProjectFile project = session.project();
  // The project's path becomes a folder: the autosave cannot write it.
  fs::remove(file);
  fs::create_directory(file);
  EXPECT_THROW(session.apply(json{{"type", "move_vertex"}, {"vertex", 0}, {"by", {1, 0, 0}}}),
               InputError);
  EXPECT_EQ(session.project(), project);
  EXPECT_EQ(session.revision(), 0u);
}

TEST(ServerSession, AGestureMergesIntoOneStep) {
  ServerTempDir dir;
  const fs::path file = test::write_block_project(dir.root());
  EditorSession session(file);
  const json move = {{"type", "move_vertex"}, {"vertex", 0}, {"by", {0.05, 0, 0}}};
  EXPECT_FALSE(session.apply(move, "drag-1").merged);
  SessionChange c = session.apply(move, "drag-1");
  EXPECT_TRUE(c.merged);
  c = session.apply(move, "drag-1");
  EXPECT_TRUE(c.merged);
  EXPECT_EQ(c.num_states, 2u);
  const History& h = read_project(file).history;
  ASSERT_EQ(h.steps().size(), 1u);
  EXPECT_EQ(h.steps()[0].edits.size(), 3u);
  EXPECT_EQ(h.steps()[0].gesture, "drag-1");
  c = session.apply(move);  // no gesture: a step of its own
  EXPECT_FALSE(c.merged);
  EXPECT_EQ(c.num_states, 3u);
  session.undo();
  c = session.undo();  // the whole drag at once
  EXPECT_EQ(c.cursor, 0u);
  EXPECT_NEAR(c.blocks.vertex(VertexId{0}).position.x(), 0.0, 1e-12);
}

TEST(ServerSession, BuildsAreCachedByStructure) {
  ServerTempDir dir;
  const fs::path file = test::write_block_project(dir.root());
  EditorSession session(file);
  BuildOutcome a = session.build();
  EXPECT_FALSE(a.cached);
  EXPECT_EQ(a.build->result.mesh.num_hexes(), 2 * 8);
  EXPECT_TRUE(session.build().cached);
  EXPECT_EQ(session.build().build, a.build);
  // A draft request is served by the full build of the same structure.
  BuildOutcome d = session.build({.part = "", .draft = true});
  EXPECT_TRUE(d.cached);
  EXPECT_FALSE(d.build->draft);
  session.apply(json{{"type", "set_divisions"}, {"all", true}, {"count", 3}});
  d = session.build({.part = "", .draft = true});
  EXPECT_FALSE(d.cached);
  EXPECT_TRUE(d.build->draft);
  EXPECT_EQ(d.build->result.mesh.num_hexes(), 2 * 27);
  EXPECT_EQ(d.build->revision, 1u);
  session.undo();  // back to the first structure: its build is found again
  const BuildOutcome back = session.build();
  EXPECT_TRUE(back.cached);
  EXPECT_EQ(back.build, a.build);
  EXPECT_THROW(session.build({.part = "femur"}), InputError);
}

TEST(ServerSession, ALockFindsTheMeshBuilt) {
  ServerTempDir dir;
  const fs::path file = test::write_block_project(dir.root());
  EditorSession session(file);
  const BuildOutcome a = session.build();
  // Locking a vertex changes the structure, not its mesh: no rebuild, and
  // the export of the current mesh needs none either.
  session.apply(json{{"type", "lock_vertex"}, {"vertex", 0}});
  ASSERT_TRUE(session.project().part(0).blocks().vertex(VertexId{0}).locked);
  const BuildOutcome locked = session.build();
  EXPECT_TRUE(locked.cached);
  EXPECT_EQ(locked.build, a.build);
  ExportBuild how;
  const std::string vtu = session.export_bytes(export_format_from_name("vtu"), &how);
  EXPECT_TRUE(how.needed);
  EXPECT_TRUE(how.cached);
  EXPECT_FALSE(vtu.empty());
  // A move of another vertex does change the mesh: built now, and said so.
  session.apply(json{{"type", "move_vertex"}, {"vertex", 1}, {"by", {0.1, 0.0, 0.0}}});
  (void)session.export_bytes(export_format_from_name("vtu"), &how);
  EXPECT_TRUE(how.needed);
  EXPECT_FALSE(how.cached);
  EXPECT_GT(how.seconds, 0.0);
  EXPECT_TRUE(session.build().cached);
  EXPECT_NE(session.build().build, a.build);
}

TEST(ServerSession, ABuildWithASurfaceMatchesBuildProject) {
  ServerTempDir dir;
  const fs::path file = test::write_phalanx_project(dir.root());
  EditorSession session(file);
  const BuildOutcome full = session.build();
  PhaseLog log;
  const ProjectBuildResult expected = build_project(read_project(file), file, log);
  EXPECT_EQ(full.build->result.mesh.nodes, expected.mesh.nodes);
  EXPECT_EQ(full.build->result.mesh.hexes, expected.mesh.hexes);
  EXPECT_GT(full.build->boundary.quads.size(), 0u);
  EXPECT_TRUE(full.build->result.optimize.ran);
  ASSERT_NE(session.surface(), nullptr);
  EXPECT_EQ(session.surface()->surface.num_triangles(), 2 * 32 * 31);
  // A draft of another structure skips optimization and the boundary layer:
  // the blocks' own hexes, one fewer per boundary quad of the draft.
  session.apply(json{{"type", "move_vertex"}, {"vertex", 0}, {"by", {-0.2, 0, 0}}}, "drag");
  const BuildOutcome draft = session.build({.part = "", .draft = true});
  EXPECT_TRUE(draft.build->draft);
  EXPECT_FALSE(draft.build->result.optimize.ran);
  EXPECT_FALSE(draft.build->result.layer.inserted);
  EXPECT_TRUE(full.build->result.layer.inserted);
  // ... and Winslow's interior (the full build's default) for the harmonic one.
  EXPECT_EQ(draft.build->result.elliptic.iterations, 0);
  EXPECT_GT(full.build->result.elliptic.iterations, 0);
  EXPECT_EQ(
      draft.build->result.mesh.num_hexes() + static_cast<Index>(draft.build->boundary.quads.size()),
      full.build->result.mesh.num_hexes());
}

TEST(ServerSession, SaveAndLoadStayUnderTheRoot) {
  ServerTempDir dir;
  const fs::path file = test::write_phalanx_project(dir.root());
  EditorSession session(file);
  session.apply(json{{"type", "move_vertex"}, {"vertex", 0}, {"by", {-0.2, 0, 0}}});
  fs::create_directories(dir.root() / "copies");
  const fs::path copy = session.save_copy("copies/p2.femesh.json");
  EXPECT_EQ(copy, dir.root() / "copies" / "p2.femesh.json");
  const ProjectFile saved = read_project(copy);
  EXPECT_EQ(saved.history, session.project().history);
  // The surface path is rewritten relative to the copy, naming the same file.
  EXPECT_EQ(*saved.surface, "../bones/phalanx.stl");
  EXPECT_EQ(fs::canonical(*project_surface_path(saved, copy)),
            fs::canonical(dir.root() / "bones" / "phalanx.stl"));
  for (const std::string bad :
       {"../x.femesh.json", "/etc/x.femesh.json", "copies/../../x.femesh.json", "notes.txt", ""}) {
    EXPECT_THROW(session.save_copy(bad), InputError) << bad;
  }
  EXPECT_FALSE(fs::exists(dir.outside() / "x.femesh.json"));
  // Load the copy: it becomes the session's project, and autosaves there.
  const SessionChange c = session.load("copies/p2.femesh.json");
  EXPECT_EQ(c.action, "load");
  EXPECT_EQ(session.project_path(), copy);
  session.undo();
  EXPECT_EQ(read_project(copy).history.cursor(), 0u);
  EXPECT_EQ(read_project(file).history.cursor(), 1u);
  EXPECT_THROW(session.load("../phalanx.femesh.json"), InputError);
  EXPECT_THROW(session.load("missing.femesh.json"), InputError);
}

TEST(ServerSession, TheModelIsCheckedThenSaved) {
  ServerTempDir dir;
  const fs::path file = test::write_block_project(dir.root());
  EditorSession session(file);
  const json model = {{"materials", {{{"name", "bone"}, {"E", 17000.0}, {"nu", 0.3}}}}};
  const SessionChange c = session.set_model(model);
  EXPECT_EQ(c.action, "model");
  ASSERT_EQ(read_project(file).model.materials.size(), 1u);
  const std::string bytes = read_bytes(file);
  EXPECT_THROW(session.set_model({{"materials", {{{"name", "bone"}, {"E", -1.0}, {"nu", 0.3}}}}}),
               InputError);
  EXPECT_THROW(session.set_model({{"matrials", json::array()}}), InputError);
  EXPECT_EQ(read_bytes(file), bytes);
}

TEST(ServerSession, TheProjectMustBeUnderTheRoot) {
  ServerTempDir dir;
  const fs::path file = test::write_block_project(dir.outside());
  EXPECT_THROW(EditorSession(file, dir.root()), InputError);
  EXPECT_THROW(EditorSession(dir.root() / "none.femesh.json"), InputError);
  EXPECT_NO_THROW(EditorSession(file, dir.outside()));
}

}  // namespace
}  // namespace femesh
