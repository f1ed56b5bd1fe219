// The rubber band's rule (node_rule::Frustum, docs/model.md): the nodes on the
// inner side of every plane, evaluated on the mesh by GET /api/sets as the
// deck has them; written back as it was sent; a bad frustum refused with the
// field named and nothing changed.
#include <gtest/gtest.h>

#include <array>
#include <set>

#include "femesh/server/api.hpp"
#include "server_test_support.hpp"

namespace femesh {
namespace {

using nlohmann::json;
using test::get;
using test::put;
using test::ServerTempDir;

// A perspective frustum: an eye at (1, 0.5, 5) looking down -z, the band's
// four planes through the eye and the lines x = 0.4 / 1.6 and y = 0.2 / 0.8
// at z = 1 (the top of write_block_project's blocks, x 0..2, y, z 0..1).
std::vector<std::array<double, 4>> band_planes() {
  const Vec3 eye(1, 0.5, 5);
  const std::array<Vec3, 4> at = {Vec3(0.4, 0.2, 1), Vec3(1.6, 0.2, 1), Vec3(1.6, 0.8, 1),
                                  Vec3(0.4, 0.8, 1)};
  const Vec3 centre(1, 0.5, 1);
  std::vector<std::array<double, 4>> planes;
  for (int i = 0; i < 4; ++i) {
    Vec3 n = (at[i] - eye).cross(at[(i + 1) % 4] - eye).normalized();
    double d = n.dot(eye);
    if (n.dot(centre) > d) {
      n = -n;
      d = -d;
    }
    planes.push_back({n[0], n[1], n[2], d + 1e-9});
  }
  return planes;
}

TEST(ServerFrustumSet, NodesInsideEveryPlaneAsTheDeckHasThem) {
  ServerTempDir dir;
  EditorSession session(test::write_block_project(dir.root()));
  const auto planes = band_planes();
  json rule = {{"planes", planes}, {"surface_only", false}};
  json model = {{"node_sets", {{{"name", "band"}, {"frustum", rule}}}}};
  ASSERT_EQ(put(session, "/api/model", model).status, 200);
  // Written back as sent.
  const json back = json::parse(get(session, "/api/model").body)["model"]["node_sets"][0];
  EXPECT_EQ(back["frustum"], rule);

  const ApiResponse r = get(session, "/api/sets");
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = json::parse(r.body);
  ASSERT_EQ(j["node_sets"].size(), 1u) << j.dump();
  const HexMesh& mesh = session.build({}).build->result.mesh;
  // Expected: every node whose ray from the eye meets z = 1 inside the band
  // (the frustum widens downwards), found from the mesh itself.
  const Vec3 eye(1, 0.5, 5);
  std::set<Index> expected;
  for (Index n = 0; n < mesh.num_nodes(); ++n) {
    const Vec3 p = mesh.nodes[n];
    const double t = (eye[2] - 1) / (eye[2] - p[2]);
    const Vec3 q = eye + t * (p - eye);
    if (q[0] >= 0.4 - 1e-9 && q[0] <= 1.6 + 1e-9 && q[1] >= 0.2 - 1e-9 && q[1] <= 0.8 + 1e-9)
      expected.insert(n);
  }
  ASSERT_FALSE(expected.empty());
  ASSERT_LT(expected.size(), static_cast<std::size_t>(mesh.num_nodes()));
  EXPECT_EQ(j["node_sets"][0]["nodes"].get<std::set<Index>>(), expected);
  EXPECT_EQ(j["node_sets"][0]["rule"]["frustum"]["planes"].size(), 4u);

  // surface_only: those of them on the boundary (the blocks' outer faces).
  rule["surface_only"] = true;
  model = {{"node_sets", {{{"name", "band"}, {"frustum", rule}}}}};
  ASSERT_EQ(put(session, "/api/model", model).status, 200);
  const json s = json::parse(get(session, "/api/sets").body)["node_sets"][0];
  std::set<Index> on_boundary;
  for (Index n : expected) {
    const Vec3 p = mesh.nodes[n];
    if (p[0] < 1e-9 || p[0] > 2 - 1e-9 || p[1] < 1e-9 || p[1] > 1 - 1e-9 || p[2] < 1e-9 ||
        p[2] > 1 - 1e-9)
      on_boundary.insert(n);
  }
  ASSERT_LT(on_boundary.size(), expected.size());  // the band reaches interior nodes
  EXPECT_EQ(s["nodes"].get<std::set<Index>>(), on_boundary);
}

TEST(ServerFrustumSet, BadFrustumRefusedNamingIt) {
  ServerTempDir dir;
  EditorSession session(test::write_block_project(dir.root()));
  const std::uint64_t before = session.revision();
  for (const char* bad : {R"({"planes": []})", R"({"planes": [[0, 0, 0, 1]]})",
                          R"({"planes": [[1, 0, 0]]})", R"({"planes": [[1, 0, 0, 1]], "x": 1})"}) {
    const json model = {{"node_sets", {{{"name", "band"}, {"frustum", json::parse(bad)}}}}};
    const ApiResponse r = put(session, "/api/model", model);
    EXPECT_EQ(r.status, 400) << bad << ": " << r.body;
    // The message names the set or the field.
    EXPECT_TRUE(r.body.find("band") != std::string::npos ||
                r.body.find("frustum") != std::string::npos)
        << r.body;
  }
  EXPECT_EQ(session.revision(), before);
  EXPECT_TRUE(session.project().model.node_sets.empty());
}

}  // namespace
}  // namespace femesh
