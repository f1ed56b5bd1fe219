// What the server tests that go over the wire share: the real HTTP server on
// its own thread for the life of the object (port 0: a free one).
#pragma once

#include <chrono>
#include <thread>

#include "femesh/server/http_server.hpp"

namespace femesh::test {

class RunningServer {
 public:
  // Returns once the server listens (or after 10 s: the test then fails on
  // its first request).
  RunningServer(EditorSession& session, const HttpServerOptions& options)
      : server_(session, options), thread_([this] { server_.run(); }) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!server_.running() && std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  ~RunningServer() {
    server_.stop();
    thread_.join();
  }
  RunningServer(const RunningServer&) = delete;
  RunningServer& operator=(const RunningServer&) = delete;

  HttpServer& server() { return server_; }

 private:
  HttpServer server_;
  std::thread thread_;
};

}  // namespace femesh::test
