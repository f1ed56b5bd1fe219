// handle_api's sets, CT materials and build status: the model's sets
// evaluated on the mesh as the solver deck has them (and a failing set
// reported while the others show), CT materials proven before they are set,
// their values per hex against the density and power laws, refused settings
// changing nothing, and the build status while a build runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <thread>

#include "femesh/server/api.hpp"
#include "image/image_test_support.hpp"
#include "server_test_support.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::read_bytes;
using test::ServerTempDir;

using test::get;
using test::put;

// The two unit blocks of write_block_project (x 0..2, y and z 0..1), 2
// divisions per chain: 4 x 2 x 2 hexes, 5 x 3 x 3 nodes.
TEST(ServerSets, TheModelsSetsAsTheDeckHasThem) {
  ServerTempDir dir;
  EditorSession session(test::write_block_project(dir.root()));
  const json model = json::parse(R"({
    "node_sets": [
      {"name": "left", "box": {"min": [-0.1, -0.1, -0.1], "max": [0.1, 1.1, 1.1]}},
      {"name": "left_face", "block_face": {"block": 0, "side": 0}},
      {"name": "far", "box": {"min": [10, 10, 10], "max": [11, 11, 11]}},
      {"name": "both", "union": ["left", "far"]},
      {"name": "one", "nearest": {"point": [2, 1, 1]}}],
    "element_sets": [{"name": "second", "blocks": [1]}],
    "surfaces": [{"name": "right", "block_face": {"block": 1, "side": 1}}]})");
  ASSERT_EQ(put(session, "/api/model", model).status, 200);

  const ApiResponse r = get(session, "/api/sets");
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = json::parse(r.body);
  const HexMesh& mesh = session.build({}).build->result.mesh;
  auto node_set = [&](const std::string& name) {
    for (const json& s : j["node_sets"])
      if (s["name"] == name) return s;
    return json();
  };
  // "left": the 9 nodes at x = 0, found from the mesh itself.
  std::set<Index> at_x0;
  for (Index n = 0; n < mesh.num_nodes(); ++n)
    if (std::abs(mesh.nodes[n][0]) < 1e-12) at_x0.insert(n);
  ASSERT_EQ(at_x0.size(), 9u);
  const json left = node_set("left");
  ASSERT_TRUE(left.is_object()) << j.dump();
  EXPECT_EQ(left["count"], 9);
  EXPECT_EQ(left["nodes"].get<std::set<Index>>(), at_x0);
  EXPECT_EQ(left["rule"]["box"]["max"][0], 0.1);
  EXPECT_EQ(node_set("left_face")["nodes"].get<std::set<Index>>(), at_x0);
  const json one = node_set("one");
  ASSERT_EQ(one["nodes"].size(), 1u);
  const Vec3 corner = mesh.nodes[one["nodes"][0].get<Index>()];
  EXPECT_EQ(corner, Vec3(2, 1, 1));
  // The empty box and the union over it fail; the others still show.
  EXPECT_TRUE(node_set("far").is_null());
  EXPECT_TRUE(node_set("both").is_null());
  ASSERT_EQ(j["errors"].size(), 2u) << j["errors"].dump();
  EXPECT_EQ(j["errors"][0]["name"], "far");
  EXPECT_NE(j["errors"][0]["message"].get<std::string>().find("empty"), std::string::npos);
  EXPECT_EQ(j["errors"][1]["name"], "both");
  // Reserved whole-part sets are not listed.
  EXPECT_TRUE(node_set("nodes").is_null());

  ASSERT_EQ(j["element_sets"].size(), 1u);
  const json second = j["element_sets"][0];
  EXPECT_EQ(second["count"], 8);
  for (const json& h : second["hexes"]) EXPECT_EQ(mesh.hex_block[h.get<Index>()], 1);

  ASSERT_EQ(j["surfaces"].size(), 1u);
  const json right = j["surfaces"][0];
  EXPECT_EQ(right["count"], 4);
  ASSERT_EQ(right["quads"].size(), 16u);
  for (const json& n : right["quads"]) EXPECT_DOUBLE_EQ(mesh.nodes[n.get<Index>()][0], 2.0);
  ASSERT_EQ(right["faces"].size(), 8u);
  for (std::size_t f = 0; f < 4; ++f) {
    EXPECT_EQ(mesh.hex_block[right["faces"][2 * f].get<Index>()], 1);
    const int label = right["faces"][2 * f + 1];
    EXPECT_TRUE(label >= 1 && label <= 6);
  }
  // The deck refuses the model (an empty set); the editor's view does not.
  EXPECT_EQ(get(session, "/api/export?format=inp").status, 400);
}

// A CT whose HU grows linearly with x over the blocks: 500 + 500 x.
fs::path write_ramp_ct(const fs::path& dir) {
  const CtImage im = test::make_image(
      {31, 21, 21}, Vec3(0.1, 0.1, 0.1), Vec3(-0.5, -0.5, -0.5), Mat3::Identity(),
      [](Index i, Index, Index) { return static_cast<float>(500.0 + 500.0 * (-0.5 + 0.1 * i)); });
  test::write_mha(dir / "ct.mha", im);
  return dir / "ct.mha";
}

json ramp_settings() {
  return json::parse(R"({"image": "ct.mha", "method": "gauss_hu",
    "calibration": {"alpha": 0.0, "beta": 0.0008},
    "power_law": {"a": 0.0, "b": 6850.0, "c": 1.49},
    "binning": {"method": "equal_width", "num_bins": 4}})");
}

TEST(ServerMaterials, SetProvenAndColouredByModulus) {
  ServerTempDir dir;
  write_ramp_ct(dir.root());
  EditorSession session(test::write_block_project(dir.root()));
  EXPECT_TRUE(json::parse(get(session, "/api/materials").body)["materials"].is_null());

  const ApiResponse r = put(session, "/api/materials", {{"materials", ramp_settings()}});
  ASSERT_EQ(r.status, 200) << r.body;
  const json change = json::parse(r.body);
  EXPECT_EQ(change["action"], "materials");
  EXPECT_EQ(change["summary"]["materials"].size(), 4u) << change["summary"].dump();
  // Stored relative to the project file, shown relative to the root.
  EXPECT_EQ(read_project(session.project_path()).part(0).materials["image"], "ct.mha");
  EXPECT_EQ(json::parse(get(session, "/api/materials").body)["materials"]["image"], "ct.mha");

  const json summary = json::parse(get(session, "/api/quality/summary").body);
  const auto metrics = summary["metrics"].get<std::vector<std::string>>();
  ASSERT_NE(std::find(metrics.begin(), metrics.end(), "modulus"), metrics.end());
  const ApiResponse q = get(session, "/api/quality?metric=modulus");
  ASSERT_EQ(q.status, 200) << q.body;
  const HexMesh& mesh = session.build({}).build->result.mesh;
  ASSERT_EQ(q.body.size(), 32 + 4 * mesh.hexes.size());
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    double x = 0;
    for (Index n : mesh.hexes[h]) x += mesh.nodes[n][0] / 8;
    const double rho = 0.0008 * (500.0 + 500.0 * x);
    const double expected = 6850.0 * std::pow(rho, 1.49);
    EXPECT_NEAR(test::float_at(q.body, 32 + 4 * h), expected, 1e-4 * expected) << "hex " << h;
  }
  // The export carries them: a section per material, the moduli in the .vtu.
  const ApiResponse inp = get(session, "/api/export?format=inp");
  ASSERT_EQ(inp.status, 200) << inp.body;
  EXPECT_NE(inp.body.find("_ct3_mat"), std::string::npos);
  const ApiResponse vtu = get(session, "/api/export?format=vtu");
  ASSERT_EQ(vtu.status, 200) << vtu.body;
  EXPECT_NE(vtu.body.find("Name=\"modulus\""), std::string::npos);

  // Sent back as shown, with one change: accepted.
  json again = json::parse(get(session, "/api/materials").body)["materials"];
  again["binning"]["num_bins"] = 2;
  ASSERT_EQ(put(session, "/api/materials", {{"materials", again}}).status, 200);
  EXPECT_EQ(session.project().part(0).materials["binning"]["num_bins"], 2);

  // Cleared.
  ASSERT_EQ(put(session, "/api/materials", {{"materials", nullptr}}).status, 200);
  EXPECT_TRUE(session.project().part(0).materials.is_null());
  EXPECT_EQ(get(session, "/api/quality?metric=modulus").status, 400);
}

TEST(ServerMaterials, BadSettingsChangeNothing) {
  ServerTempDir dir;
  write_ramp_ct(dir.root());
  write_ramp_ct(dir.outside());
  EditorSession session(test::write_block_project(dir.root()));
  const std::string file = read_bytes(session.project_path());
  const std::uint64_t revision = session.revision();
  auto refused = [&](const json& body, const std::string& where) {
    const ApiResponse r = put(session, "/api/materials", body);
    EXPECT_EQ(r.status, 400) << body.dump() << " -> " << r.body;
    const std::string error = json::parse(r.body).value("error", "");
    EXPECT_EQ(error.substr(0, where.size()), where) << r.body;
    EXPECT_EQ(read_bytes(session.project_path()), file);
    EXPECT_EQ(session.revision(), revision);
  };
  json s = ramp_settings();
  s["calibration"].erase("beta");
  refused({{"materials", s}}, "materials#/calibration");
  s = ramp_settings();
  s["image"] = "../ct.mha";
  refused({{"materials", s}}, "materials#/image");
  s["image"] = "missing.mha";
  refused({{"materials", s}}, "");
  s = ramp_settings();
  s["method"] = "guess";
  refused({{"materials", s}}, "materials#/method");
  refused({{"materials", 3}}, "materials");
  refused(json::object(), "body#/materials");
  refused({{"materials", ramp_settings()}, {"part", "nope"}}, "part");
  // A CT that does not cover the mesh.
  const CtImage small = test::make_image({3, 3, 3}, Vec3(0.1, 0.1, 0.1), Vec3(0, 0, 0),
                                         Mat3::Identity(), [](Index, Index, Index) { return 0.f; });
  test::write_mha(dir.root() / "small.mha", small);
  s = ramp_settings();
  s["image"] = "small.mha";
  refused({{"materials", s}}, "");
}

TEST(ServerBuildStatus, ShowsTheRunningBuildsPhase) {
  ServerTempDir dir;
  EditorSession session(test::write_phalanx_project(dir.root(), 1.0));
  const json idle = json::parse(get(session, "/api/build/status").body);
  EXPECT_EQ(idle["running"], false);
  std::thread builder([&] { session.build({}); });
  json seen;
  for (int i = 0; i < 2000 && !seen.is_object(); ++i) {
    const json j = json::parse(get(session, "/api/build/status").body);
    if (j["running"] == true && !j["phase"].get<std::string>().empty()) seen = j;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  builder.join();
  ASSERT_TRUE(seen.is_object()) << "the build's phase was never seen";
  EXPECT_EQ(seen["part"], "phalanx");
  EXPECT_EQ(seen["draft"], false);
  EXPECT_GE(seen["elapsed"].get<double>(), 0.0);
  EXPECT_EQ(seen["phases"].back(), seen["phase"]);
  const json done = json::parse(get(session, "/api/build/status").body);
  EXPECT_EQ(done["running"], false);
  EXPECT_TRUE(done["phases"].empty());
}

}  // namespace
}  // namespace femesh
