// The server against a hostile page and hostile clients (issue 20): DNS
// rebinding (Host headers that only start like a loopback address), client
// errors that used to be 500s (1e999, bytes that are not UTF-8), unbounded
// strings, and slow or idle connections that used to hold every thread.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include "femesh/server/api.hpp"
#include "femesh/server/http_server.hpp"
#include "running_server.hpp"
#include "server_test_support.hpp"
// After the femesh headers: httplib.h brings <resolv.h>, whose macro _res
// breaks Eigen's headers included after it.
// clang-format off
#include <httplib.h>
// clang-format on

namespace femesh {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::RunningServer;
using test::ServerTempDir;
using Clock = std::chrono::steady_clock;

TEST(ServerHardening, HostHeadersAreWholeTokens) {
  for (const char* ok : {"127.0.0.1", "127.0.0.1:8080", "127.1.2.3:1", "localhost", "LocalHost:80",
                         "[::1]", "[::1]:8080"}) {
    EXPECT_TRUE(is_allowed_host_header(ok, "127.0.0.1")) << ok;
  }
  for (const char* bad :
       {"127.0.0.1.attacker.example", "127.0.0.1.attacker.example:8080", "127.evil.example",
        "localhost.attacker.example", "attacker.example", "127.0.0.256", "127.0.0",
        "127.0.0.1:", "127.0.0.1:80x", "127.0.0.1:80:81", "[::1", "[::1]x", "", ":8080", "10.0.0.1",
        "127.0.0.01111"}) {
    EXPECT_FALSE(is_allowed_host_header(bad, "127.0.0.1")) << bad;
  }
  // What --host names is accepted; on 0.0.0.0 any IP literal, never a name.
  EXPECT_TRUE(is_allowed_host_header("femesh-box:8080", "femesh-box"));
  EXPECT_FALSE(is_allowed_host_header("femesh-box.attacker.example", "femesh-box"));
  EXPECT_TRUE(is_allowed_host_header("192.168.1.5:8080", "0.0.0.0"));
  EXPECT_FALSE(is_allowed_host_header("rebind.attacker.example:8080", "0.0.0.0"));
  EXPECT_FALSE(is_loopback_host("127.0.0.1.attacker.example"));
  EXPECT_TRUE(is_loopback_host("127.0.0.1"));
}

// A client error is a 400 with a JSON message, and changes nothing.
void expect_400(EditorSession& s, const ApiRequest& request, const std::string& where) {
  const std::string file = test::read_bytes(s.project_path());
  const std::uint64_t revision = s.revision();
  const ApiResponse r = handle_api(s, request);
  EXPECT_EQ(r.status, 400) << request.path << " -> " << r.body;
  const json j = json::parse(r.body, nullptr, false);
  ASSERT_TRUE(j.is_object() && j.contains("error")) << r.body;
  EXPECT_EQ(j["error"].get<std::string>().substr(0, where.size()), where) << r.body;
  EXPECT_EQ(test::read_bytes(s.project_path()), file);
  EXPECT_EQ(s.revision(), revision);
}

TEST(ServerHardening, ClientErrorsAre400NotInternalErrors) {
  ServerTempDir dir;
  EditorSession session(test::write_block_project(dir.root()));
  auto edit = [](const std::string& body) { return make_api_request("POST", "/api/edit", body); };
  expect_400(session, edit(R"({"type": "move_vertex", "vertex": 0, "by": [1e999, 0, 0]})"),
             "body: not valid JSON");
  expect_400(session, edit("{\"type\": \"lock_vertex\", \"vertex\": 0, \"gesture\": \"\xff\xfe\"}"),
             "body: not valid JSON");
  expect_400(session, edit(R"({"type": "move_vertex", "vertex": "zero", "by": [1, 0, 0]})"), "");
  expect_400(session, edit(R"({"type": "move_vertex", "vertex": 1e300, "by": [1, 0, 0]})"), "");
  // Bytes that are not UTF-8 in a query value or a path: quoted in valid JSON.
  expect_400(session, make_api_request("GET", "/api/history?part=%ff%fe"), "part");
  const ApiResponse r = handle_api(session, make_api_request("GET", "/api/no%ffthing"));
  EXPECT_EQ(r.status, 404);
  EXPECT_FALSE(json::parse(r.body, nullptr, false).is_discarded()) << r.body;
}

TEST(ServerHardening, StringFieldsAreBounded) {
  ServerTempDir dir;
  EditorSession session(test::write_block_project(dir.root()));
  const std::string huge(kMaxStringBytes + 1, 'g');
  expect_400(
      session,
      make_api_request("POST", "/api/edit",
                       json{{"type", "lock_vertex"}, {"vertex", 0}, {"gesture", huge}}.dump()),
      "body#/gesture");
  expect_400(session, make_api_request("POST", "/api/save", json{{"path", huge}}.dump()),
             "body#/path");
  expect_400(session, make_api_request("PUT", "/api/model", json{{huge, 1}}.dump()), "body#");
  expect_400(session, make_api_request("GET", "/api/mesh?part=" + huge), "query");
  expect_400(
      session,
      make_api_request("PUT", "/api/model",
                       "{\"a\": " + std::string(100000, '[') + std::string(100000, ']') + "}"),
      "body");
  // At the limit it is accepted.
  const std::string fits(kMaxStringBytes, 'g');
  EXPECT_EQ(
      test::post(session, "/api/edit", {{"type", "lock_vertex"}, {"vertex", 0}, {"gesture", fits}})
          .status,
      200);
}

TEST(ServerHardening, ARebindingHostIsRefusedOverTheWire) {
  ServerTempDir dir;
  const fs::path file = test::write_block_project(dir.root());
  EditorSession session(file);
  RunningServer running(session, {.host = "127.0.0.1", .port = 0});
  const std::string port = std::to_string(running.server().port());
  const std::string before = test::read_bytes(file);
  httplib::Client client("127.0.0.1", running.server().port());
  const httplib::Headers evil = {{"Host", "127.0.0.1.attacker.example:" + port}};
  auto r =
      client.Post("/api/edit", evil, R"({"type": "lock_vertex", "vertex": 0})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  r = client.Get("/api/export", evil);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  EXPECT_EQ(test::read_bytes(file), before);
  r = client.Get("/api/project", {{"Host", "127.0.0.1:" + port}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

int connect_to(int port) {
  const int sock = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(sock, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(sock);
    return -1;
  }
  return sock;
}

// True once the server has closed `sock`: reads (an error reply, if any) up
// to the end of the stream, which must come within 200 ms.
bool closed_by_server(int sock) {
  char buffer[512];
  timeval tv{.tv_sec = 0, .tv_usec = 200'000};
  ::setsockopt(sock, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  for (;;) {
    const ssize_t n = ::recv(sock, buffer, sizeof buffer, 0);
    if (n == 0) return true;
    if (n < 0) return errno != EAGAIN && errno != EWOULDBLOCK;
  }
}

// The deadlines are longer than the server's defaults would need: on a loaded
// machine connecting the 32 clients takes up to a few seconds (Debian's
// compiled libcpp-httplib listens with a fixed backlog of 5, so a burst of
// connections waits for SYN retransmissions, 1 s each; a fresh-clone CI run
// saw 4.1 s), and every check below must fall before the first of them could
// free a thread.
TEST(ServerHardening, SlowAndIdleClientsDoNotStarveIt) {
  ServerTempDir dir;
  EditorSession session(test::write_block_project(dir.root()));
  HttpServerOptions options{.host = "127.0.0.1", .port = 0};
  const auto deadline = std::chrono::milliseconds(10000), idle = std::chrono::milliseconds(9000);
  options.connections.request_read_deadline = deadline;
  options.connections.idle_timeout = idle;
  RunningServer running(session, options);
  const int port = running.server().port();
  auto honest_request_seconds = [&] {
    const auto start = Clock::now();
    httplib::Client client("127.0.0.1", port);
    client.set_read_timeout(5, 0);
    const auto r = client.Get("/api/project");
    EXPECT_TRUE(r) << httplib::to_string(r.error());
    if (r) EXPECT_EQ(r->status, 200);
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  // What an honest request takes here and now with no other client: the
  // slowest of three (on a loaded machine or a sanitized build it can exceed
  // the 0.5 s this bound used to be). "At once" is within 0.5 s plus three
  // times that, and at most 1.2 s; plus one SYN retransmission (1 s), which
  // the honest client's connect can meet while the backlog of 5 is full. A
  // starved request would wait for the idle timeout (9 s).
  double baseline = 0;
  for (int i = 0; i < 3; ++i) baseline = std::max(baseline, honest_request_seconds());
  const double bound = std::min(0.5 + 3 * baseline, 1.2) + 1.05;

  // 12 clients that trickle a request one byte at a time (each sends its
  // first byte as soon as it is connected), then 20 that stay idle.
  const std::string request = "GET /api/project HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Pad: ";
  std::vector<int> slow, idle_socks;
  const auto first_connect = Clock::now();
  for (int i = 0; i < 12; ++i) {
    slow.push_back(connect_to(port));
    ASSERT_GE(slow.back(), 0) << std::strerror(errno);
    ASSERT_EQ(::send(slow.back(), &request[0], 1, MSG_NOSIGNAL), 1) << std::strerror(errno);
  }
  const auto last_first_byte = Clock::now();
  for (int i = 0; i < 20; ++i) {
    idle_socks.push_back(connect_to(port));
    ASSERT_GE(idle_socks.back(), 0) << std::strerror(errno);
  }
  const auto all_connected = Clock::now();
  // The earliest a slow or idle client's thread could be freed.
  const auto first_release = first_connect + idle;
  int rounds = 0;
  for (int round = 1; round <= 3; ++round) {
    // Meanwhile an honest client is served at once, and before the server
    // let any slow or idle client go: not by a thread one of them freed.
    const double seconds = honest_request_seconds();
    EXPECT_LT(seconds, bound) << "round " << round << ", unloaded " << baseline << " s";
    EXPECT_LT(Clock::now(), first_release)
        << "round " << round << ": connecting took "
        << std::chrono::duration<double>(all_connected - first_connect).count() << " s";
    ++rounds;
    // A later round could start too close to the idle timeout to tell.
    if (Clock::now() + std::chrono::milliseconds(1500) > first_release) break;
    for (int sock : slow) {
      ASSERT_EQ(::send(sock, &request[round], 1, MSG_NOSIGNAL), 1)
          << "round " << round << ": " << std::strerror(errno);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_GE(rounds, 1);
  // Past the deadlines (10 s for a request from its first byte, 9 s idle) the
  // server has let them all go.
  std::this_thread::sleep_until(std::max(last_first_byte + deadline, all_connected + idle) +
                                std::chrono::milliseconds(800));
  for (int sock : slow) EXPECT_TRUE(closed_by_server(sock));
  for (int sock : idle_socks) EXPECT_TRUE(closed_by_server(sock));
  for (int sock : slow) ::close(sock);
  for (int sock : idle_socks) ::close(sock);
}

}  // namespace
}  // namespace femesh
