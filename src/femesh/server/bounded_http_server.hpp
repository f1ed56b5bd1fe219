// cpp-httplib's Server with a deadline on reading each request, so that slow
// clients cannot hold its threads.
//
// cpp-httplib 0.11 (Debian 12) times out each read of a socket (5 s), not a
// whole request: a client that sends one header byte every few seconds holds
// a pool thread for as long as it likes, and eight such clients stop the
// server. BoundedServer reads each connection through a stream of its own
// whose reads fail once the request has taken longer than
// `request_read_deadline` to arrive (from the first byte of the request line
// to the last byte of the body); time spent handling the request does not
// count. It also waits at most `idle_timeout` for a request on an open
// connection, serves at most `max_requests_per_connection` on one, and runs
// on `threads` threads.
#pragma once

// Before httplib.h: it includes <resolv.h>, whose macro _res breaks Eigen's
// headers (which http_server.hpp includes) if they come after it.
#include "femesh/server/http_server.hpp"
// clang-format off
#include <httplib.h>
// clang-format on

namespace femesh {

class BoundedServer : public httplib::Server {
 public:
  explicit BoundedServer(const ConnectionLimits& limits);

 private:
  bool process_and_close_socket(socket_t sock) override;
  ConnectionLimits limits_;
};

}  // namespace femesh
