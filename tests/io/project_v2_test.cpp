// The project file, version 2: several parts and a model definition, written
// and read back unchanged; version 1 files still read, as one part named
// after the surface.
#include <gtest/gtest.h>

#include "../blocks/block_test_support.hpp"
#include "femesh/core/error.hpp"
#include "femesh/project/project_description.hpp"
#include "femesh/project/project_json.hpp"
#include "io_test_support.hpp"

namespace femesh {
namespace {

ProjectFile two_part_project() {
  ProjectFile p;
  p.name = "phalanx";
  p.surface = "bones/phalanx.vtp";
  p.scale = 1000;
  p.history = History(test::block_grid(2, 1, 1, 3));
  p.history.apply(SplitBlock{BlockId{0}, 2, {}, 0.5});
  ProjectPart lunate;
  lunate.name = "lunate";
  lunate.surface = "bones/lunate.vtp";
  lunate.scale = 1000;
  lunate.element_type = ElementType::C3D20R;
  lunate.meshing = {{"smooth", 20}};
  lunate.history = History(test::block_grid(1, 1, 1, 4));
  p.more_parts.push_back(lunate);
  p.model.node_sets.push_back({"fixed", "phalanx", node_rule::BlockFace{{0, 0}}});
  p.model.node_sets.push_back({"fixed", "lunate", node_rule::Box{{0, 0, 0}, {1, 1, 0.1}, true}});
  p.model.surfaces.push_back({"top", "lunate", surface_rule::BlockFace{{0, 5}}});
  p.model.materials.push_back({"bone", 17000, 0.3, std::nullopt});
  p.model.boundaries.push_back({"phalanx", "fixed", 1, 3, 0});
  StepDef s;
  s.name = "load";
  s.nlgeom = true;
  s.pressures.push_back({"lunate", "top", 1.5});
  s.boundaries.push_back({"lunate", "fixed", 1, 3, 0});
  p.model.steps.push_back(s);
  return p;
}

TEST(IoProjectV2, TwoPartsAndAModelRoundTrip) {
  test::TempDir dir;
  const ProjectFile p = two_part_project();
  write_project(dir / "p.femesh.json", p);
  const ProjectFile back = read_project(dir / "p.femesh.json");
  EXPECT_EQ(back, p);
  ASSERT_EQ(back.num_parts(), 2);
  EXPECT_EQ(back.part(1).name, "lunate");
  EXPECT_EQ(back.part(1).element_type, ElementType::C3D20R);
  EXPECT_EQ(back.part(1).blocks().num_blocks(), 1);
  // The first part (2 blocks, split across w: both halve), by the one-part accessor.
  EXPECT_EQ(back.blocks().num_blocks(), 4);
  EXPECT_EQ(back.model.steps.at(0).pressures.at(0).value, 1.5);
  const nlohmann::json j = nlohmann::json::parse(test::read_text(dir / "p.femesh.json"));
  EXPECT_EQ(j["femesh_project_version"], 2);
  EXPECT_EQ(j["parts"].size(), 2u);
  // Written twice, byte-identical.
  const std::string first = test::read_text(dir / "p.femesh.json");
  write_project(dir / "p.femesh.json", back);
  EXPECT_EQ(test::read_text(dir / "p.femesh.json"), first);
  // show --json lists the parts and the model.
  const nlohmann::json d = describe_project(back);
  EXPECT_EQ(d["parts"][1]["name"], "lunate");
  EXPECT_EQ(d["parts"][1]["element_type"], "C3D20R");
  EXPECT_EQ(d["model"]["node_sets"].size(), 2u);
}

TEST(IoProjectV2, VersionOneFilesReadAsOnePart) {
  test::TempDir dir;
  ProjectFile p;
  p.surface = "bones/phalanx index-proximal.vtp";
  p.scale = 1000;
  p.history = History(test::block_grid(1, 1, 1, 2));
  nlohmann::json v1 = {{"femesh_project_version", 1},
                       {"surface", *p.surface},
                       {"scale", 1000},
                       {"blocks", nlohmann::json::parse(to_json(p)["parts"][0]["blocks"].dump())},
                       {"meshing", {{"smooth", 3}}}};
  test::write_text(dir / "old.femesh.json", v1.dump());
  const ProjectFile back = read_project(dir / "old.femesh.json");
  EXPECT_EQ(back.num_parts(), 1);
  EXPECT_EQ(back.name, "phalanx_index_proximal");
  EXPECT_EQ(back.surface, p.surface);
  EXPECT_EQ(back.scale, 1000);
  EXPECT_EQ(back.meshing["smooth"], 3);
  EXPECT_EQ(back.blocks(), p.blocks());
  EXPECT_TRUE(back.model.empty());
  // Errors in a version 1 file keep their version 1 pointers.
  v1["blocks"]["vertices"][1]["position"] = {1};
  test::write_text(dir / "old.femesh.json", v1.dump());
  try {
    (void)read_project(dir / "old.femesh.json");
    ADD_FAILURE() << "accepted a bad position";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), (dir / "old.femesh.json").string() + "#/blocks/vertices/1/position");
  }
}

TEST(IoProjectV2, BadPartsAndModelsAreRefusedNamingTheField) {
  test::TempDir dir;
  const auto file = dir / "p.femesh.json";
  const nlohmann::json good = to_json(two_part_project());
  auto expect_error = [&](const nlohmann::json& j, const std::string& where,
                          const std::string& reason) {
    test::write_text(file, j.dump());
    try {
      (void)read_project(file);
      ADD_FAILURE() << "accepted " << where;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), file.string() + where) << e.what();
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  };
  nlohmann::json j = good;
  j["parts"][1]["name"] = "phalanx";
  expect_error(j, "#/parts/1/name", "duplicate part name");
  j = good;
  j["parts"][1]["element_type"] = "C3D27";
  expect_error(j, "#/parts/1/element_type", "C3D20R");
  j = good;
  j["parts"][0]["colour"] = "red";
  expect_error(j, "#/parts/0/colour", "unknown key");
  j = good;
  j["parts"] = nlohmann::json::array();
  expect_error(j, "#/parts", "at least one part");
  j = good;
  j["model"]["materials"][0]["nu"] = 0.7;
  expect_error(j, "#/model", "material 'bone': nu = 0.7");
  j = good;
  j["model"]["steps"][0]["pressures"][0]["part"] = "phalanx";
  expect_error(j, "#/model", "'top' is in part 'lunate', not in part 'phalanx'");
}

}  // namespace
}  // namespace femesh
