// handle_api: every endpoint, the edits equal to the library's, the binary
// layouts read back and checked against the mesh, and every bad request
// (malformed JSON, unknown edit type, bad id, wrong method, wrong content
// type, oversized body, paths outside the root) refused with nothing changed.
#include "femesh/server/api.hpp"

#include <gtest/gtest.h>

#include "femesh/blocks/blocks_json.hpp"
#include "femesh/core/error.hpp"
#include "femesh/project/project_description.hpp"
#include "femesh/server/quality_arrays.hpp"
#include "femesh/surface/read_surface.hpp"
#include "server_test_support.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::read_bytes;
using test::ServerTempDir;

using test::body_of;
using test::get;
using test::post;
std::string header(const ApiResponse& r, const std::string& name) {
  for (const auto& [n, v] : r.headers) {
    if (n == name) return v;
  }
  return {};
}

// Checks that a request is refused with `status` and an error naming `where`,
// and that neither the project file nor the session changed.
void expect_refused(EditorSession& s, const ApiRequest& request, int status,
                    const std::string& where = {}) {
  const std::string file = read_bytes(s.project_path());
  const ProjectFile project = s.project();
  const std::uint64_t revision = s.revision();
  const ApiResponse r = handle_api(s, request, {.max_body_bytes = 4096});
  EXPECT_EQ(r.status, status) << request.method << " " << request.path << " " << request.body
                              << " -> " << r.body;
  EXPECT_EQ(r.content_type, "application/json");
  const json j = json::parse(r.body, nullptr, false);
  ASSERT_TRUE(j.is_object() && j.contains("error")) << r.body;
  if (!where.empty()) {
    EXPECT_EQ(j["error"].get<std::string>().substr(0, where.size()), where) << r.body;
  }
  EXPECT_EQ(read_bytes(s.project_path()), file);
  EXPECT_EQ(s.project(), project);
  EXPECT_EQ(s.revision(), revision);
}

TEST(ServerApi, EachEditEqualsTheLibrarysAndUndoRedo) {
  ServerTempDir dir;
  const fs::path file = test::write_block_project(dir.root());
  EditorSession session(file);
  ProjectFile expected = read_project(file);
  for (const json& j : test::edits_of_every_type()) {
    bool library_ok = true;
    try {
      expected.history.apply(edit_from_json(j));
    } catch (const InputError&) {
      library_ok = false;
    }
    const ApiResponse r = post(session, "/api/edit", j);
    EXPECT_EQ(r.status, library_ok ? 200 : 400) << j.dump() << " -> " << r.body;
    if (r.status == 200) {
      const json b = body_of(r);
      EXPECT_EQ(b["action"], j["type"]);
      EXPECT_EQ(b["blocks"], describe_block_structure(expected.blocks()));
    }
    EXPECT_EQ(read_project(file), expected) << j.dump();
  }
  json b = body_of(post(session, "/api/undo"));
  expected.history.undo();
  EXPECT_EQ(b["action"], "undo");
  EXPECT_EQ(b["can_redo"], true);
  EXPECT_EQ(read_project(file), expected);
  b = body_of(post(session, "/api/redo", {{"part", "blocks"}}));
  expected.history.redo();
  EXPECT_EQ(b["cursor"], expected.history.cursor());
  EXPECT_EQ(read_project(file), expected);
  expect_refused(session, make_api_request("POST", "/api/redo", "{}"), 400, "redo");

  const json h = body_of(get(session, "/api/history"));
  EXPECT_EQ(h["cursor"], expected.history.cursor());
  EXPECT_EQ(h["num_states"], expected.history.states().size());
  EXPECT_EQ(h["steps"], to_json(expected.history)["steps"]);
}

TEST(ServerApi, GesturesMergeAndTheProjectDescribesItself) {
  ServerTempDir dir;
  EditorSession session(test::write_block_project(dir.root()));
  json move = {{"type", "move_vertex"}, {"vertex", 0}, {"by", {0.1, 0, 0}}, {"gesture", "g1"}};
  EXPECT_EQ(body_of(post(session, "/api/edit", move))["merged"], false);
  EXPECT_EQ(body_of(post(session, "/api/edit", move))["merged"], true);
  const json p = body_of(get(session, "/api/project"));
  EXPECT_EQ(p["revision"], 2);
  EXPECT_EQ(p["file"], "blocks.femesh.json");
  EXPECT_EQ(p["project"]["femesh_project_version"], 2);
  EXPECT_FALSE(p["project"]["parts"][0].contains("history"));
  EXPECT_TRUE(p["description"].contains("diagnostics"));
  EXPECT_EQ(p["description"]["valid"], true);
  EXPECT_EQ(p["description"]["history"]["cursor"], 1);
  const json index = body_of(get(session, "/api"));
  EXPECT_GE(index["endpoints"].size(), 15u);
}

TEST(ServerApi, EveryPartsBlocks) {
  ServerTempDir dir;
  const fs::path file = test::write_block_project(dir.root());
  ProjectFile p = read_project(file);
  ProjectPart second;
  second.name = "second";
  second.history = History(test::block_grid(1, 1, 1, 3));
  p.more_parts.push_back(second);
  write_project(file, p);
  EditorSession session(file);
  const json move = {{"type", "move_vertex"}, {"vertex", 0}, {"by", {0, 0, 1}}, {"part", "second"}};
  ASSERT_EQ(post(session, "/api/edit", move).status, 200);
  const json b = body_of(get(session, "/api/blocks?part=second"));
  EXPECT_EQ(b["part"], "second");
  EXPECT_EQ(b["parts"], json::array({"blocks", "second"}));
  EXPECT_EQ(b["revision"], 1);
  EXPECT_EQ(b["valid"], true);
  EXPECT_EQ(b["blocks"], describe_block_structure(session.project().part(1).blocks()));
  EXPECT_EQ(b["blocks"]["blocks"].size(), 1u);
  // The first part by default, untouched by the edit of the second.
  const json first = body_of(get(session, "/api/blocks"));
  EXPECT_EQ(first["part"], "blocks");
  EXPECT_EQ(first["blocks"], describe_block_structure(test::block_grid(2, 1, 1, 2)));
  expect_refused(session, make_api_request("GET", "/api/blocks?part=nope"), 400, "part");
  expect_refused(session, make_api_request("GET", "/api/blocks?prat=second"), 400, "prat");
}

TEST(ServerApi, BadRequestsAreRefusedAndChangeNothing) {
  ServerTempDir dir;
  EditorSession session(test::write_block_project(dir.root()));
  post(session, "/api/edit", {{"type", "lock_vertex"}, {"vertex", 3}});
  auto edit = [](const std::string& body) { return make_api_request("POST", "/api/edit", body); };
  expect_refused(session, edit("{\"type\": \"move_vertex\", "), 400, "body: not valid JSON");
  expect_refused(session, edit("[1, 2]"), 400, "body: expected a JSON object");
  expect_refused(session, edit(R"({"type": "warp_block", "block": 0})"), 400, "edit#/type");
  expect_refused(session, edit(R"({"type": "move_vertex", "vertex": 99, "by": [1, 0, 0]})"), 400,
                 "vertex 99");
  expect_refused(session, edit(R"({"type": "move_vertex", "vertex": 3, "by": [1, 0, 0]})"), 400,
                 "vertex 3");
  expect_refused(session, edit(R"({"type": "move_vertex", "vertex": 0, "by": [1, 0]})"), 400,
                 "edit#/by");
  expect_refused(session, edit(R"({"type": "lock_vertex", "vertex": 0, "colour": 1})"), 400,
                 "edit#/colour");
  expect_refused(session, edit(R"({"type": "lock_vertex", "vertex": 0, "gesture": 7})"), 400,
                 "body#/gesture");
  expect_refused(session, edit(R"({"type": "lock_vertex", "vertex": 0, "part": "femur"})"), 400,
                 "part");
  expect_refused(session, make_api_request("POST", "/api/undo", R"({"steps": 2})"), 400,
                 "body#/steps");
  // Methods, endpoints, content types, sizes, query parameters.
  expect_refused(session, make_api_request("GET", "/api/edit"), 405, "/api/edit");
  {
    const ApiResponse r = handle_api(session, make_api_request("DELETE", "/api/mesh"));
    EXPECT_EQ(r.status, 405);
    EXPECT_EQ(header(r, "Allow"), "GET");
  }
  expect_refused(session, make_api_request("GET", "/api/nothing"), 404, "/api/nothing");
  expect_refused(session,
                 make_api_request("POST", "/api/edit", R"({"type": "lock_vertex", "vertex": 0})",
                                  "text/plain"),
                 415, "Content-Type");
  expect_refused(session,
                 make_api_request("POST", "/api/edit",
                                  R"({"type": "lock_vertex", "vertex": 0, "pad": ")" +
                                      std::string(5000, 'x') + "\"}"),
                 413, "body");
  expect_refused(session, make_api_request("GET", "/api/history?part=femur"), 400, "part");
  expect_refused(session, make_api_request("GET", "/api/mesh?draft=maybe"), 400, "draft");
  expect_refused(session, make_api_request("GET", "/api/mesh?colour=red"), 400, "colour");
  expect_refused(session, make_api_request("GET", "/api/quality?metric=beauty"), 400, "metric");
  expect_refused(session, make_api_request("GET", "/api/export?format=stl"), 400, "format");
  expect_refused(session, make_api_request("GET", "/api/project", "{}"), 400, "body");
  expect_refused(session, make_api_request("PUT", "/api/model", R"({"materials": 3})"), 400,
                 "model#/materials");
  expect_refused(session, make_api_request("PUT", "/api/model", ""), 400, "body");
  // The server still works.
  EXPECT_EQ(post(session, "/api/edit", {{"type", "lock_vertex"}, {"vertex", 0}}).status, 200);
}

TEST(ServerApi, PathsOutsideTheRootAreRefused) {
  ServerTempDir dir;
  EditorSession session(test::write_block_project(dir.root()));
  fs::create_directories(dir.outside() / "elsewhere");
  fs::create_directory_symlink(dir.outside() / "elsewhere", dir.root() / "link");
  fs::create_symlink(dir.outside() / "missing.femesh.json", dir.root() / "dangling.femesh.json");
  fs::create_symlink(dir.outside() / "missing.inp", dir.root() / "dangling.inp");
  for (const std::string bad :
       {"../x.femesh.json", "/etc/x.femesh.json", "a/../../x.femesh.json", "link/x.femesh.json",
        "dangling.femesh.json", "./../root/../../x.femesh.json"}) {
    expect_refused(session, make_api_request("POST", "/api/save", json{{"path", bad}}.dump()), 400,
                   "path");
    expect_refused(session, make_api_request("POST", "/api/load", json{{"path", bad}}.dump()), 400,
                   "path");
    std::string as_export = bad;
    as_export.replace(as_export.find(".femesh.json"), 12, ".inp");
    expect_refused(session,
                   make_api_request("POST", "/api/export", json{{"path", as_export}}.dump()), 400,
                   "path");
  }
  expect_refused(session, make_api_request("POST", "/api/save", R"({"path": 3})"), 400,
                 "body#/path");
  expect_refused(session, make_api_request("POST", "/api/save", "{}"), 400, "body#/path");
  // Nothing was written outside, through the link or the dangling link.
  EXPECT_FALSE(fs::exists(dir.outside() / "x.femesh.json"));
  EXPECT_FALSE(fs::exists(dir.outside() / "x.inp"));
  EXPECT_TRUE(fs::is_empty(dir.outside() / "elsewhere"));
  EXPECT_FALSE(fs::exists(dir.outside() / "missing.femesh.json"));
  EXPECT_FALSE(fs::exists(dir.outside() / "missing.inp"));
  // Inside is fine, also through ".." that stays inside.
  fs::create_directories(dir.root() / "a");
  const ApiResponse r = post(session, "/api/save", {{"path", "a/../copy.femesh.json"}});
  EXPECT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(body_of(r)["saved"], "copy.femesh.json");
  EXPECT_EQ(read_project(dir.root() / "copy.femesh.json"), session.project());
  EXPECT_EQ(post(session, "/api/load", {{"path", "copy.femesh.json"}}).status, 200);
  EXPECT_EQ(body_of(get(session, "/api/project"))["file"], "copy.femesh.json");
}

TEST(ServerApi, BuildMeshQualityAndSurfaceBuffersMatchTheMesh) {
  ServerTempDir dir;
  const fs::path file = test::write_phalanx_project(dir.root());
  EditorSession session(file);
  const ApiResponse built = post(session, "/api/build", {{"draft", true}});
  ASSERT_EQ(built.status, 200) << built.body;
  const json b = body_of(built);
  EXPECT_EQ(b["draft"], true);
  EXPECT_EQ(b["cached"], false);
  EXPECT_GT(b["mesh"]["hexes"].get<int>(), 100);
  EXPECT_TRUE(b["quality"].contains("metrics"));
  EXPECT_GT(b["seconds"].get<double>(), 0.0);
  EXPECT_TRUE(b["phases"].contains("encode mesh"));

  const BuildOutcome o = session.build({.part = "", .draft = true});
  ASSERT_TRUE(o.cached);
  const HexMesh& mesh = o.build->result.mesh;

  const ApiResponse mr = get(session, "/api/mesh?draft=1");
  ASSERT_EQ(mr.status, 200) << mr.body;
  EXPECT_EQ(mr.content_type, "application/octet-stream");
  EXPECT_EQ(header(mr, "X-Femesh-Draft"), "1");
  EXPECT_EQ(header(mr, "X-Femesh-Cached"), "1");  // built by the POST above
  const test::ParsedMesh m = test::parse_mesh_buffer(mr.body);
  EXPECT_EQ(m.flags, 1u);
  ASSERT_EQ(m.nodes.size(), 3 * mesh.nodes.size());
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(m.nodes[3 * i + k], static_cast<float>(mesh.nodes[i][k]));
    }
  }
  ASSERT_EQ(m.hexes.size(), 8 * mesh.hexes.size());
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    for (int c = 0; c < 8; ++c) {
      EXPECT_EQ(m.hexes[8 * h + c], static_cast<std::uint32_t>(mesh.hexes[h][c]));
      EXPECT_LT(m.hexes[8 * h + c], mesh.nodes.size());
    }
    EXPECT_EQ(m.blocks[h], mesh.hex_block[h]);
  }
  // Boundary quads: faces of their hex, on nodes of the surface.
  ASSERT_GT(m.quad_hex.size(), 0u);
  EXPECT_EQ(m.quads.size(), 4 * m.quad_hex.size());
  for (std::size_t q = 0; q < m.quad_hex.size(); ++q) {
    ASSERT_LT(m.quad_hex[q], mesh.hexes.size());
    const Hex& hex = mesh.hexes[m.quad_hex[q]];
    for (int c = 0; c < 4; ++c) {
      const auto node = static_cast<Index>(m.quads[4 * q + c]);
      EXPECT_NE(std::find(hex.begin(), hex.end(), node), hex.end());
      EXPECT_EQ(mesh.node_on_surface[node], 1);
    }
  }

  const ApiResponse qr = get(session, "/api/quality?metric=scaled_jacobian&draft=1");
  ASSERT_EQ(qr.status, 200) << qr.body;
  ASSERT_EQ(qr.body.size(), 32 + 4 * mesh.hexes.size());
  EXPECT_EQ(qr.body.substr(0, 4), "FQLT");
  EXPECT_EQ(test::word(qr.body, 2), mesh.hexes.size());
  const QualityArray sj = quality_array(o.build->result.quality, "scaled_jacobian");
  EXPECT_EQ(test::word(qr.body, 3), sj.index);
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    EXPECT_EQ(test::float_at(qr.body, 32 + 4 * h), static_cast<float>((*sj.values)[h]));
  }
  const json qs = body_of(get(session, "/api/quality/summary?draft=1"));
  EXPECT_EQ(qs["quality"]["num_hexes"], mesh.num_hexes());
  EXPECT_EQ(qs["metrics"], quality_array_names());

  const ApiResponse sr = get(session, "/api/surface");
  ASSERT_EQ(sr.status, 200) << sr.body;
  const TriangleSurface surface = read_surface(dir.root() / "bones" / "phalanx.stl").surface;
  EXPECT_EQ(sr.body.substr(0, 4), "FSRF");
  const std::size_t np = test::word(sr.body, 2), nt = test::word(sr.body, 3);
  EXPECT_EQ(np, surface.points.size());
  EXPECT_EQ(nt, surface.triangles.size());
  ASSERT_EQ(sr.body.size(), 32 + 4 * (3 * np + 3 * nt));
  for (std::size_t i = 0; i < np; ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(test::float_at(sr.body, 32 + 4 * (3 * i + k)),
                static_cast<float>(surface.points[i][k]));
    }
  }
  for (std::size_t t = 0; t < 3 * nt; ++t) EXPECT_LT(test::word(sr.body, 8 + 3 * np + t), np);
}

TEST(ServerApi, ASurfacelessProjectHasNoSurface) {
  ServerTempDir dir;
  EditorSession session(test::write_block_project(dir.root()));
  expect_refused(session, make_api_request("GET", "/api/surface"), 404, "surface");
  const ApiResponse mr = get(session, "/api/mesh");
  ASSERT_EQ(mr.status, 200);
  EXPECT_EQ(header(mr, "X-Femesh-Cached"), "0");  // this request built it
  EXPECT_EQ(header(get(session, "/api/mesh"), "X-Femesh-Cached"), "1");
  const test::ParsedMesh m = test::parse_mesh_buffer(mr.body);
  EXPECT_EQ(m.flags, 0u);
  EXPECT_EQ(m.hexes.size(), 8u * 16);
  EXPECT_EQ(m.quad_hex.size(), 2u * (2 * 2 + 4 * 2 + 4 * 2));  // the faces of a 4 x 2 x 2 grid
}

// The page asks for the quality values of the mesh it draws by its revision:
// after an edit, that build's values (from the cache), never the new
// structure's and never a build; a revision no longer cached is a 409.
TEST(ServerApi, ARevisionsBuildComesFromTheCacheOnly) {
  ServerTempDir dir;
  EditorSession session(test::write_block_project(dir.root()));
  const json first = body_of(post(session, "/api/build", {{"draft", true}}));
  const std::uint64_t rev = first["revision"];
  const int hexes = first["mesh"]["hexes"];
  // Three more divisions along one chain: a mesh of another size.
  const json edit = {{"type", "set_divisions"}, {"block", 0}, {"axis", 0}, {"count", 7}};
  ASSERT_EQ(post(session, "/api/edit", edit).status, 200);
  ASSERT_GT(session.revision(), rev);

  const std::string q = "?draft=1&revision=" + std::to_string(rev);
  const ApiResponse mr = get(session, "/api/mesh" + q);
  ASSERT_EQ(mr.status, 200) << mr.body;
  EXPECT_EQ(header(mr, "X-Femesh-Revision"), std::to_string(rev));
  EXPECT_EQ(header(mr, "X-Femesh-Cached"), "1");
  EXPECT_EQ(test::parse_mesh_buffer(mr.body).hexes.size(), 8u * hexes);
  const ApiResponse qr = get(session, "/api/quality" + q + "&metric=scaled_jacobian");
  ASSERT_EQ(qr.status, 200) << qr.body;
  EXPECT_EQ(test::word(qr.body, 2), static_cast<std::uint32_t>(hexes));  // one value per hex of it
  const json summary = body_of(get(session, "/api/quality/summary" + q));
  EXPECT_EQ(summary["revision"], rev);
  EXPECT_EQ(summary["quality"]["num_hexes"], hexes);
  EXPECT_EQ(body_of(get(session, "/api/sets" + q))["revision"], rev);
  // Nothing built for the new structure meanwhile: its draft is built now.
  const json now = body_of(post(session, "/api/build", {{"draft", true}}));
  EXPECT_EQ(now["cached"], false);
  EXPECT_NE(now["mesh"]["hexes"].get<int>(), hexes);

  const std::uint64_t never = session.revision() + 100;
  expect_refused(session, make_api_request("GET", "/api/quality?revision=" + std::to_string(never)),
                 409, "revision " + std::to_string(never));
  expect_refused(session, make_api_request("GET", "/api/mesh?revision=x1"), 400, "revision");
  expect_refused(session, make_api_request("GET", "/api/mesh?revision=-1"), 400, "revision");
}

TEST(ServerApi, ExportAndSaveWriteWhatTheCliWrites) {
  ServerTempDir dir;
  EditorSession session(test::write_block_project(dir.root()));
  const ApiResponse inp = get(session, "/api/export?format=inp");
  ASSERT_EQ(inp.status, 200) << inp.body;
  EXPECT_EQ(inp.body.substr(0, 8), "*HEADING");
  EXPECT_NE(inp.body.find("*ELEMENT, TYPE=C3D8"), std::string::npos);
  EXPECT_EQ(header(inp, "Content-Disposition"), "attachment; filename=\"blocks.inp\"");
  for (const char* format : {"vtu", "feb", "msh"}) {
    const ApiResponse r = get(session, std::string("/api/export?format=") + format);
    EXPECT_EQ(r.status, 200) << format << ": " << r.body;
    EXPECT_GT(r.body.size(), 100u) << format;
  }
  const ApiResponse w = post(session, "/api/export", {{"path", "out.inp"}});
  ASSERT_EQ(w.status, 200) << w.body;
  EXPECT_EQ(read_bytes(dir.root() / "out.inp"), inp.body);
  EXPECT_EQ(post(session, "/api/export", {{"path", "out.stl"}}).status, 400);
  EXPECT_FALSE(fs::exists(dir.root() / "out.stl"));
  const ApiResponse s = post(session, "/api/save", {{"path", "saved.femesh.json"}});
  ASSERT_EQ(s.status, 200) << s.body;
  EXPECT_EQ(read_project(dir.root() / "saved.femesh.json"), session.project());
}

TEST(ServerApi, TheModelEndpoints) {
  ServerTempDir dir;
  EditorSession session(test::write_block_project(dir.root()));
  const json model = {{"materials", {{{"name", "bone"}, {"E", 17000.0}, {"nu", 0.3}}}}};
  const ApiResponse put = handle_api(session, make_api_request("PUT", "/api/model", model.dump()));
  ASSERT_EQ(put.status, 200) << put.body;
  const json got = body_of(get(session, "/api/model"));
  EXPECT_EQ(got["model"]["materials"][0]["name"], "bone");
  EXPECT_EQ(got["parts"], json::array({"blocks"}));
  expect_refused(session,
                 make_api_request("PUT", "/api/model",
                                  R"({"materials": [{"name": "bone", "E": 0, "nu": 0.3}]})"),
                 400, "material");
}

TEST(ServerApi, QueriesAreDecoded) {
  const ApiRequest r = make_api_request("GET", "/api/mesh?part=a%20b&draft=1&x");
  EXPECT_EQ(r.path, "/api/mesh");
  EXPECT_EQ(r.query.at("part"), "a b");
  EXPECT_EQ(r.query.at("draft"), "1");
  EXPECT_EQ(r.query.at("x"), "");
}

}  // namespace
}  // namespace femesh
