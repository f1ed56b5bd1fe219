// See http_server.hpp.
#include "femesh/server/http_server.hpp"

#include <httplib.h>
#include <sys/socket.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <chrono>
#include <optional>
#include <string_view>
#include <thread>

#include "femesh/core/error.hpp"
#include "femesh/server/api.hpp"
#include "femesh/server/bounded_http_server.hpp"
#include "femesh/server/safe_path.hpp"
#include "femesh/server/web_files.hpp"

namespace femesh {

namespace fs = std::filesystem;

namespace {

std::string lowercase_ascii(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool all_digits(std::string_view s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

// Four decimal octets 0..255, nothing else: "127.0.0.1" yes, "127.0.0.1.evil" no.
std::optional<std::array<int, 4>> ipv4_octets(std::string_view s) {
  std::array<int, 4> octets{};
  for (int k = 0; k < 4; ++k) {
    const std::size_t dot = k < 3 ? s.find('.') : s.size();
    if (dot == std::string_view::npos) return std::nullopt;
    const std::string_view part = s.substr(0, dot);
    if (!all_digits(part) || part.size() > 3) return std::nullopt;
    octets[k] = std::stoi(std::string(part));
    if (octets[k] > 255) return std::nullopt;
    s = k < 3 ? s.substr(dot + 1) : std::string_view{};
  }
  return octets;
}

// A bracketed IPv6 literal, "[...]" of hex digits, colons and dots only.
bool is_ipv6_literal(std::string_view s) {
  if (s.size() < 4 || s.front() != '[' || s.back() != ']') return false;
  return std::all_of(s.begin() + 1, s.end() - 1,
                     [](unsigned char c) { return std::isxdigit(c) != 0 || c == ':' || c == '.'; });
}

}  // namespace

bool is_loopback_host(const std::string& host) {
  const std::string h = lowercase_ascii(host);
  if (h == "localhost" || h == "::1" || h == "[::1]") return true;
  const auto octets = ipv4_octets(h);
  return octets && (*octets)[0] == 127;
}

std::optional<std::string> host_header_name(const std::string& header) {
  std::string name = header;
  std::string port;
  if (!name.empty() && name.front() == '[') {
    const std::size_t close = name.find(']');
    if (close == std::string::npos) return std::nullopt;
    port = name.substr(close + 1);
    name = name.substr(0, close + 1);
  } else if (const std::size_t colon = name.find(':'); colon != std::string::npos) {
    port = name.substr(colon);
    name = name.substr(0, colon);
  }
  if (!port.empty() && !(port.front() == ':' && all_digits(std::string_view(port).substr(1)))) {
    return std::nullopt;
  }
  if (name.empty()) return std::nullopt;
  return lowercase_ascii(name);
}

bool is_allowed_host_header(const std::string& header, const std::string& bound_host) {
  const std::optional<std::string> name = host_header_name(header);
  if (!name) return false;
  if (is_loopback_host(*name)) return true;
  const std::string bound = lowercase_ascii(bound_host);
  if (*name == bound || *name == "[" + bound + "]") return true;
  // Bound to every address: any IP literal names this machine, and a literal
  // cannot be rebound (DNS rebinding needs a name). Names are still refused.
  if (bound == "0.0.0.0" || bound == "::") return ipv4_octets(*name) || is_ipv6_literal(*name);
  return false;
}

namespace {

// cpp-httplib compresses a reply whose Content-Type is exactly one of a list
// (text/*, application/json, application/javascript, ...) when the request
// offers it, and prefers brotli at its slowest quality: about 1.5 s for a
// reply of 600 KB (a node set of 10^5 ids), far more than sending it over
// loopback or a tunnel. JSON is sent with its charset, which is off that list.
std::string wire_content_type(const std::string& type) {
  return type == "application/json" ? "application/json; charset=utf-8" : type;
}

void send(httplib::Response& res, const ApiResponse& r) {
  res.status = r.status;
  for (const auto& [name, value] : r.headers) res.set_header(name, value);
  res.set_content(r.body, wire_content_type(r.content_type));
}

ApiRequest api_request_of(const httplib::Request& req) {
  ApiRequest r;
  r.method = req.method;
  r.path = req.path;
  for (const auto& [key, value] : req.params) r.query.emplace(key, value);  // the first of each
  r.body = req.body;
  r.content_type = req.get_header_value("Content-Type");
  return r;
}

}  // namespace

struct HttpServer::Impl {
  EditorSession& session;
  HttpServerOptions options;
  std::optional<fs::path> web_dir;
  BoundedServer server;
  int port = -1;
  std::atomic<bool> stop_requested{false};
  std::atomic<bool> run_entered{false};
  std::atomic<bool> run_finished{false};

  Impl(EditorSession& s, const HttpServerOptions& o)
      : session(s), options(o), server(o.connections) {}
};

HttpServer::HttpServer(EditorSession& session, const HttpServerOptions& options)
    : impl_(std::make_unique<Impl>(session, options)) {
  Impl& m = *impl_;
  if (options.web_dir) m.web_dir = canonical_directory(*options.web_dir, "--web");
  httplib::Server& s = m.server;
  s.set_payload_max_length(options.max_body_bytes);
  // SO_REUSEADDR only: cpp-httplib's default adds SO_REUSEPORT, with which a
  // second server on the same port would share it with the first, unnoticed.
  s.set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  s.set_default_headers({{"Cache-Control", "no-store"}, {"X-Content-Type-Options", "nosniff"}});

  s.set_pre_routing_handler(
      [host = options.host](const httplib::Request& req, httplib::Response& res) {
        if (!is_allowed_host_header(req.get_header_value("Host"), host)) {
          send(res, error_response(403, "Host: \"" + req.get_header_value("Host") +
                                            "\" is not this server's address (a loopback address, "
                                            "localhost, or the --host it listens on)"));
          return httplib::Server::HandlerResponse::Handled;
        }
        return httplib::Server::HandlerResponse::Unhandled;
      });

  const ApiLimits limits{.max_body_bytes = options.max_body_bytes};
  auto api = [&m, limits](const httplib::Request& req, httplib::Response& res) {
    send(res, handle_api(m.session, api_request_of(req), limits));
  };
  const std::string api_pattern = R"(/api(/.*)?)";
  s.Get(api_pattern, api);
  s.Post(api_pattern, api);
  s.Put(api_pattern, api);
  s.Patch(api_pattern, api);
  s.Delete(api_pattern, api);
  s.Options(api_pattern, api);

  s.Get(".*", [&m](const httplib::Request& req, httplib::Response& res) {
    send(res, web_file_response(m.web_dir, req.path));
  });
  auto not_allowed = [](const httplib::Request& req, httplib::Response& res) {
    ApiResponse r =
        error_response(405, req.path + ": method " + req.method + " not allowed; allowed: GET");
    r.headers.emplace_back("Allow", "GET");
    send(res, r);
  };
  s.Post(".*", not_allowed);
  s.Put(".*", not_allowed);
  s.Patch(".*", not_allowed);
  s.Delete(".*", not_allowed);

  // cpp-httplib's own errors (413, 400 for a malformed request, 404) come without a body.
  s.set_error_handler(httplib::Server::HandlerWithResponse(
      [limits](const httplib::Request&, httplib::Response& res) {
        if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
        std::string message = "request: HTTP " + std::to_string(res.status);
        if (res.status == 413) {
          message = "body: over the limit of " + std::to_string(limits.max_body_bytes) + " bytes";
        }
        res.set_content(nlohmann::json{{"error", message}}.dump(),
                        wire_content_type("application/json"));
        return httplib::Server::HandlerResponse::Handled;
      }));
  s.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        std::string what = "unknown exception";
        try {
          if (ep) std::rethrow_exception(ep);
        } catch (const std::exception& e) {
          what = e.what();
        } catch (...) {
        }
        send(res, error_response(500, "internal error: " + what));
      });
  if (options.request_log) {
    s.set_logger(
        [log = options.request_log](const httplib::Request& req, const httplib::Response& res) {
          log(req.method + " " + req.path + " " + std::to_string(res.status) + " " +
              std::to_string(res.body.size()));
        });
  }

  if (options.host.empty()) throw InputError("--host", "is empty");
  if (options.port < 0 || options.port > 65535) {
    throw InputError("--port", std::to_string(options.port) + ": expected 0..65535");
  }
  if (options.port == 0) {
    m.port = s.bind_to_any_port(options.host);
  } else if (s.bind_to_port(options.host, options.port)) {
    m.port = options.port;
  }
  if (m.port <= 0) {
    throw InputError(options.port == 0 ? "--host" : "--port",
                     "cannot listen on " + options.host + ":" + std::to_string(options.port) +
                         " (address in use, or not this machine's)");
  }
}

HttpServer::~HttpServer() { stop(); }

int HttpServer::port() const { return impl_->port; }

std::string HttpServer::url() const {
  const std::string& h = impl_->options.host;
  const bool v6 = h.find(':') != std::string::npos && h.front() != '[';
  const std::string host = v6 ? "[" + h + "]" : (h == "0.0.0.0" || h == "::" ? "127.0.0.1" : h);
  return "http://" + host + ":" + std::to_string(impl_->port) + "/";
}

bool HttpServer::run() {
  impl_->run_entered = true;
  bool ok = true;
  if (!impl_->stop_requested) ok = impl_->server.listen_after_bind();
  impl_->run_finished = true;
  return ok;
}

void HttpServer::stop() {
  impl_->stop_requested = true;
  if (impl_->run_entered) {
    // run() may be between its check and listening: wait until it listens or returns.
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!impl_->run_finished && !impl_->server.is_running() &&
           std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  impl_->server.stop();
}

bool HttpServer::running() const { return impl_->server.is_running(); }

}  // namespace femesh
