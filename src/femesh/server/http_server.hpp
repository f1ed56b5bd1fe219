// `femesh serve`'s HTTP server: cpp-httplib bound to handle_api and the page.
//
// Routes: every method on /api and /api/... goes to handle_api (server/api.hpp);
// GET of anything else is a static file of the web folder (server/web_files.hpp),
// other methods there are 405. Rules on top of handle_api's:
//   - bound to 127.0.0.1 unless options.host says otherwise; port 0 picks a
//     free port (port() tells which);
//   - request bodies over options.max_body_bytes are refused with 413 before
//     they reach the API (cpp-httplib's payload limit), request lines and
//     headers are limited by cpp-httplib (8 KiB each, the request line too);
//   - a request must arrive whole within connections.request_read_deadline,
//     an open connection idle for connections.idle_timeout is closed, and the
//     server has connections.threads threads: slow clients cannot starve it;
//   - a request whose Host header is not a loopback address, localhost or the
//     --host the server listens on is refused with 403 (is_allowed_host_header):
//     a web page on another site cannot reach the server by DNS rebinding;
//   - every response says Cache-Control: no-store and X-Content-Type-Options:
//     nosniff; errors without a body (cpp-httplib's own) get the JSON
//     {"error": ...} body of the API.
// The server runs on cpp-httplib's thread pool; handle_api and EditorSession
// are thread-safe. This file (and what links femesh_http) is the only place
// that sees cpp-httplib.
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "femesh/server/editor_session.hpp"

namespace femesh {

// Bounds on each connection, so that slow or idle clients cannot hold the
// server's threads (bounded_http_server.hpp says how).
struct ConnectionLimits {
  std::chrono::milliseconds request_read_deadline{10'000};
  std::chrono::milliseconds idle_timeout{2'000};    // for a request on an open connection
  std::chrono::milliseconds write_timeout{10'000};  // for each write to make progress
  std::size_t max_requests_per_connection = 100;
  std::size_t threads = 64;
};

struct HttpServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;                                     // 0: any free port
  std::optional<std::filesystem::path> web_dir;        // the built page; none: the built-in page
  std::size_t max_body_bytes = std::size_t{16} << 20;  // 16 MiB
  // Called after each request with "METHOD PATH STATUS BYTES"; none: silent.
  std::function<void(const std::string&)> request_log;
  ConnectionLimits connections;
};

class HttpServer {
 public:
  // Binds the socket (so the port is known and taken before run()). Throws
  // InputError("--port" or "--host", ...) if it cannot, or ("--web", ...) for
  // a web folder that does not exist.
  HttpServer(EditorSession& session, const HttpServerOptions& options);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  int port() const;
  std::string url() const;  // "http://127.0.0.1:8080/"

  // Serves until stop(); returns false if listening failed.
  bool run();
  // Thread-safe; also safe before run() starts or after it returned.
  void stop();
  bool running() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// True for a literal loopback address (four decimal octets in 127.0.0.0/8,
// "::1", "[::1]") and "localhost", any case; "127.0.0.1.example" is a name.
bool is_loopback_host(const std::string& host);

// The host of a Host header, lowercased, without its port: "LocalHost:8080" ->
// "localhost", "[::1]:80" -> "[::1]"; none if malformed (a port not all digits).
std::optional<std::string> host_header_name(const std::string& header);

// Whether a request's Host header names this server, which listens on
// `bound_host`: a loopback address or localhost, or bound_host itself (and any
// IP literal if bound to 0.0.0.0 or ::). Whole tokens, so a DNS-rebinding page
// (Host: 127.0.0.1.attacker.example) is refused.
bool is_allowed_host_header(const std::string& header, const std::string& bound_host);

}  // namespace femesh
