// One real HTTP round trip: the server on a free port in a thread, a
// cpp-httplib client posting an edit, fetching the mesh and the page, sending
// an oversized body (413) and a foreign Host (403), then a clean stop.
#include "femesh/server/http_server.hpp"

#include <gtest/gtest.h>
#include <httplib.h>

#include "femesh/core/error.hpp"
#include "femesh/server/safe_path.hpp"
#include "running_server.hpp"
#include "server_test_support.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::RunningServer;
using test::ServerTempDir;

TEST(ServerHttp, RoundTrip) {
  ServerTempDir dir;
  const fs::path file = test::write_block_project(dir.root());
  EditorSession session(file);
  fs::create_directories(dir.root() / "web");
  { std::ofstream(dir.root() / "web" / "app.js") << "console.log('femesh');\n"; }
  RunningServer running(session, {.host = "127.0.0.1",
                                  .port = 0,
                                  .web_dir = dir.root() / "web",
                                  .max_body_bytes = 1 << 20,
                                  .request_log = {}});
  HttpServer& server = running.server();
  ASSERT_TRUE(server.running());
  ASSERT_GT(server.port(), 0);
  EXPECT_EQ(server.url(), "http://127.0.0.1:" + std::to_string(server.port()) + "/");

  httplib::Client client("127.0.0.1", server.port());
  // An edit: applied and saved.
  const json edit = {{"type", "move_vertex"}, {"vertex", 0}, {"by", {-0.25, 0, 0}}};
  auto r = client.Post("/api/edit", edit.dump(), "application/json");
  ASSERT_TRUE(r) << httplib::to_string(r.error());
  EXPECT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(json::parse(r->body)["action"], "move_vertex");
  EXPECT_EQ(r->get_header_value("Cache-Control"), "no-store");
  EXPECT_DOUBLE_EQ(read_project(file).blocks().vertex(VertexId{0}).position.x(), -0.25);

  // The mesh, as binary, with the moved vertex in it.
  r = client.Get("/api/mesh");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/octet-stream");
  const test::ParsedMesh m = test::parse_mesh_buffer(r->body);
  ASSERT_EQ(m.hexes.size(), 8u * 16);
  EXPECT_EQ(m.nodes[0], -0.25f);

  // Bad requests over the wire: a 400 with a message, nothing changed.
  const std::string before = test::read_bytes(file);
  r = client.Post("/api/edit", "{not json", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(json::parse(r->body)["error"].get<std::string>().substr(0, 4), "body");
  r = client.Post("/api/save", R"({"path": "../escape.femesh.json"})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_FALSE(fs::exists(dir.outside() / "escape.femesh.json"));
  // A body over the limit: 413 before the API sees it.
  r = client.Post("/api/edit", std::string((1 << 20) + 1000, ' '), "application/json");
  ASSERT_TRUE(r) << httplib::to_string(r.error());
  EXPECT_EQ(r->status, 413);
  EXPECT_NE(r->body.find("limit"), std::string::npos) << r->body;
  // A simple cross-site POST (text/plain) is refused.
  r = client.Post("/api/undo", "", "text/plain");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 415);
  EXPECT_EQ(test::read_bytes(file), before);
  EXPECT_EQ(session.revision(), 1u);

  // A request naming another host (DNS rebinding) is refused.
  r = client.Get("/api/project", {{"Host", "attacker.example:80"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  r = client.Get("/api/project", {{"Host", "localhost:" + std::to_string(server.port())}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);

  // Static files: the web folder's, with their MIME type; traversal refused.
  r = client.Get("/app.js");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/javascript; charset=utf-8");
  // Scripts and JSON are sent as they are even when the browser offers brotli
  // (cpp-httplib's brotli takes seconds on the page's bundle).
  client.set_decompress(false);
  for (const char* path : {"/app.js", "/api/project"}) {
    r = client.Get(path, {{"Accept-Encoding", "gzip, deflate, br"}});
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200) << path;
    EXPECT_FALSE(r->has_header("Content-Encoding"))
        << path << ": " << r->get_header_value("Content-Encoding");
  }
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/json; charset=utf-8");
  EXPECT_TRUE(json::accept(r->body)) << r->body;
  r = client.Get("/");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);  // no index.html in web/: the built-in page
  EXPECT_NE(r->body.find("not built"), std::string::npos);
  r = client.Get("/../blocks.femesh.json");
  ASSERT_TRUE(r);
  EXPECT_NE(r->status, 200);
  r = client.Get("/%2e%2e/blocks.femesh.json");
  ASSERT_TRUE(r);
  EXPECT_NE(r->status, 200);
  r = client.Delete("/app.js");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 405);
}

TEST(ServerHttp, StopsBeforeOrWithoutRunning) {
  ServerTempDir dir;
  EditorSession session(test::write_block_project(dir.root()));
  {
    HttpServer server(session, {.host = "127.0.0.1", .port = 0});
    server.stop();
    EXPECT_TRUE(server.run());  // returns at once: it was stopped
  }
  // A taken port is an error naming --port.
  HttpServer first(session, {.host = "127.0.0.1", .port = 0});
  try {
    HttpServer second(session, {.host = "127.0.0.1", .port = first.port()});
    ADD_FAILURE() << "bound a taken port";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--port");
  }
  EXPECT_THROW(HttpServer(session, {.host = "127.0.0.1", .port = 0, .web_dir = dir.root() / "no"}),
               InputError);
}

}  // namespace
}  // namespace femesh
