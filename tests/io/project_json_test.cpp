#include "femesh/project/project_json.hpp"

#include <gtest/gtest.h>

#include "../blocks/block_test_support.hpp"
#include "femesh/blocks/apply_edit.hpp"
#include "femesh/core/error.hpp"
#include "femesh/io/iafemesh_blocks.hpp"
#include "io_test_support.hpp"

namespace femesh {
namespace {

ProjectFile sample_project() {
  const auto path = std::filesystem::path(FEMESH_SHARED_DATA) / "blocks" / "iafemesh_BBox6.vtk";
  // The IA-FEMesh file where the shared data is present, else two unit blocks.
  BlockStructure s = test::block_grid(2, 1, 1, 3);
  if (std::filesystem::exists(path)) s = read_iafemesh_blocks(path);
  ProjectFile p;
  p.surface = "bones/phalanx.vtp";
  p.scale = 1000;
  p.meshing = {{"smooth", 5}, {"fallback", false}};
  p.history = History(s);
  if (s.num_blocks() > 0) {
    p.history.apply(SplitBlock{BlockId{0}, 0, {}, 0.5});
    p.history.apply(MoveVertex{VertexId{0}, Vec3(0.1, 0, 0), {}}, "drag");
    p.history.apply(SetDivisions{AllChains{}, 3, {}});
    p.history.undo();
  }
  return p;
}

TEST(IoProject, WriteReadRoundTrip) {
  test::TempDir dir;
  const ProjectFile p = sample_project();
  write_project(dir / "p.femesh.json", p);
  const ProjectFile back = read_project(dir / "p.femesh.json");
  EXPECT_EQ(back, p);
  EXPECT_EQ(back.history.cursor(), p.history.cursor());
  EXPECT_EQ(back.meshing["smooth"], 5);
  // Written twice, byte-identical.
  const std::string first = test::read_text(dir / "p.femesh.json");
  write_project(dir / "p.femesh.json", back);
  EXPECT_EQ(test::read_text(dir / "p.femesh.json"), first);
}

TEST(IoProject, MalformedFilesNameTheField) {
  test::TempDir dir;
  const auto file = dir / "p.femesh.json";
  auto expect_error = [&](const nlohmann::json& j, const std::string& where) {
    test::write_text(file, j.dump());
    try {
      (void)read_project(file);
      ADD_FAILURE() << "accepted " << j.dump();
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), file.string() + where) << e.what();
    }
  };
  const nlohmann::json good = to_json(sample_project());
  nlohmann::json j = good;
  j["femesh_project_version"] = 99;
  expect_error(j, "#/femesh_project_version");
  j = good;
  j.erase("femesh_project_version");
  expect_error(j, "#/femesh_project_version");
  j = good;
  j["parts"][0]["scale"] = -1;
  expect_error(j, "#/parts/0/scale");
  j = good;
  j["parts"][0]["blocks"]["vertices"][2]["position"] = {1, 2};
  expect_error(j, "#/parts/0/blocks/vertices/2/position");
  j = good;
  j["parts"][0]["history"]["steps"][0]["edits"][0]["type"] = "twist";
  expect_error(j, "#/parts/0/history/steps/0/edits/0/type");
  test::write_text(file, "{ not json");
  EXPECT_THROW((void)read_project(file), InputError);
}

TEST(IoProject, ProjectWithoutHistoryOrSurface) {
  test::TempDir dir;
  ProjectFile p;
  write_project(dir / "p.femesh.json", p);
  nlohmann::json j = nlohmann::json::parse(test::read_text(dir / "p.femesh.json"));
  EXPECT_TRUE(j["parts"][0]["surface"].is_null());
  j["parts"][0].erase("history");
  test::write_text(dir / "p.femesh.json", j.dump());
  EXPECT_EQ(read_project(dir / "p.femesh.json"), p);
}

}  // namespace
}  // namespace femesh
