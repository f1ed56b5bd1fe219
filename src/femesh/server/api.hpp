// The editor's JSON API as a pure function: a request in, a response out.
//
// handle_api maps one request onto EditorSession (server/editor_session.hpp)
// and knows nothing of sockets: the HTTP layer (server/http_server.hpp)
// converts to and from these structs, and the tests call it directly. The
// endpoints, their bodies and replies, and the binary layouts are in
// docs/server.md; in short:
//   GET  /api                   the endpoints
//   GET  /api/project           project JSON (without history states),
//                               description and structure check diagnostics
//   POST /api/load              {"path"}: open another project under the root
//   POST /api/edit              an edit (docs/project_file.md) + "gesture", "part"
//   POST /api/undo, /api/redo   {"part"} optional
//   GET  /api/history           ?part=: cursor, states, the steps' edits
//   GET  /api/blocks            ?part=: a part's structure as a change describes it
//   GET  /api/model, PUT /api/model   the model definition (sets, materials, ...)
//   POST /api/build             {"part", "draft"}: mesh; counts, quality, timings
//   GET  /api/build/status      the build running now: phase, elapsed seconds
//   GET  /api/mesh              ?part=&draft=: binary mesh (mesh_buffers.hpp)
//   GET  /api/quality           ?metric=&part=&draft=: binary Float32 per hex
//   GET  /api/quality/summary   ?part=&draft=: the quality summary as JSON
//   GET  /api/surface           ?part=: binary surface
//   GET  /api/sets              ?part=&draft=: the model's sets on the mesh
//   GET  /api/materials, PUT /api/materials   a part's CT-material settings
//   POST /api/save              {"path"}: a copy of the project under the root
//   GET  /api/export            ?format=inp|vtu|feb|msh: the file's bytes
//   POST /api/export            {"path"}: the file written under the root
//
// Every error is a JSON body {"error": "<where>: <reason>"}, and the request
// changed nothing: 400 for bad input (malformed JSON, an unknown edit type or
// field, a bad id, a path outside the root: every InputError), 404 for an
// unknown endpoint (or a part without a surface), 405 for a wrong method
// (with Allow), 413 for a body over limits.max_body_bytes, 415 for a POST or
// PUT whose Content-Type is not application/json (a cross-site page cannot
// send that without the browser asking first, which this server never
// allows), 500 for a bug (the message says "internal error"). A string over
// kMaxStringBytes anywhere in a body or query is a 400; so is a number JSON
// cannot hold (1e999) or bytes that are not UTF-8. Unknown query
// parameters and body keys are refused (400), as the project reader does.
// Thread safety: as EditorSession's; handle_api may run on many threads.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "femesh/server/editor_session.hpp"

namespace femesh {

// The longest string (value or key) a JSON body or a query parameter may hold.
inline constexpr std::size_t kMaxStringBytes = 4096;

struct ApiRequest {
  std::string method;                        // "GET", "POST", "PUT", ...
  std::string path;                          // "/api/edit": no query string
  std::map<std::string, std::string> query;  // decoded query parameters
  std::string body;
  std::string content_type;  // the Content-Type header, "" if none
};

struct ApiResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;                                          // JSON text, or binary bytes
  std::vector<std::pair<std::string, std::string>> headers;  // Allow, Content-Disposition, ...
};

struct ApiLimits {
  std::size_t max_body_bytes = std::size_t{16} << 20;  // 16 MiB
};

// A request from a target with a query string ("/api/mesh?part=a&draft=1",
// percent-encoded as in a URL); for tests and tools.
ApiRequest make_api_request(std::string method, const std::string& target, std::string body = {},
                            std::string content_type = "application/json");

ApiResponse handle_api(EditorSession& session, const ApiRequest& request,
                       const ApiLimits& limits = {});

// {"error": message} with that status.
ApiResponse error_response(int status, const std::string& message);

}  // namespace femesh
