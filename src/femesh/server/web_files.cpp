// See web_files.hpp.
#include "femesh/server/web_files.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <utility>

#include "femesh/core/error.hpp"
#include "femesh/server/safe_path.hpp"

namespace femesh {

namespace fs = std::filesystem;

std::string mime_type_of(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::pair<const char*, const char*> kTypes[] = {
      {".html", "text/html; charset=utf-8"},
      {".htm", "text/html; charset=utf-8"},
      // Not text/javascript: cpp-httplib (0.11, as Debian builds it) compresses
      // text/* with brotli at its slowest setting whenever the browser offers
      // "br", about 2 s for the page's 850 KB bundle at every load; a type
      // with a parameter is not on its list (server/http_server.cpp).
      {".js", "application/javascript; charset=utf-8"},
      {".mjs", "application/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json; charset=utf-8"},
      {".map", "application/json; charset=utf-8"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".jpeg", "image/jpeg"},
      {".ico", "image/x-icon"},
      {".wasm", "application/wasm"},
      {".txt", "text/plain; charset=utf-8"},
      {".woff2", "font/woff2"},
  };
  for (const auto& [e, type] : kTypes) {
    if (ext == e) return type;
  }
  return "application/octet-stream";
}

std::string builtin_index_page() {
  return R"(<!doctype html>
<html lang="en">
<head><meta charset="utf-8"><title>femesh serve</title>
<style>body{font:15px/1.5 system-ui,sans-serif;max-width:44em;margin:3em auto;padding:0 1em}
code{background:#f2f2f2;padding:0 .2em}</style></head>
<body>
<h1>femesh serve</h1>
<p>The editor page is not built (no <code>index.html</code> in the web folder; give one with
<code>femesh serve --web DIR</code>). The JSON API is running:</p>
<ul>
<li><a href="/api">GET /api</a>: the endpoints</li>
<li><a href="/api/project">GET /api/project</a>: the project, its description and diagnostics</li>
<li><a href="/api/history">GET /api/history</a>: the undo history</li>
</ul>
<p>See <code>docs/server.md</code> for the edits, the binary mesh layout and the security rules.</p>
</body>
</html>
)";
}

ApiResponse web_file_response(const std::optional<fs::path>& web_dir,
                              const std::string& request_path) {
  std::string relative = request_path;
  while (!relative.empty() && relative.front() == '/') relative.erase(0, 1);
  if (relative.empty()) relative = "index.html";
  auto builtin = [] {
    ApiResponse r;
    r.content_type = "text/html; charset=utf-8";
    r.body = builtin_index_page();
    return r;
  };
  const bool is_index = relative == "index.html";
  if (!web_dir) {
    return is_index ? builtin() : error_response(404, request_path + ": not found");
  }
  fs::path file;
  try {
    file = resolve_under_root(*web_dir, relative, request_path);
  } catch (const InputError& e) {
    return error_response(400, e.what());
  }
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    return is_index ? builtin() : error_response(404, request_path + ": not found");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) return error_response(404, request_path + ": cannot be read");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  ApiResponse r;
  r.content_type = mime_type_of(file);
  r.body = std::move(bytes).str();
  return r;
}

}  // namespace femesh
