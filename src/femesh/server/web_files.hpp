// The editor page's static files, served for every GET outside /api.
//
// web_file_response(web_dir, "/app.js") reads web_dir/app.js, with the MIME
// type of its extension (mime_type_of). "/" is "/index.html". Paths are
// resolved under web_dir by resolve_under_root (safe_path.hpp): "..", absolute
// paths and symbolic links leading out are refused (400); a missing file or a
// directory is 404. Without a web folder (or without its index.html) "/" and
// "/index.html" get a small built-in page saying the editor page is not built
// and listing the API, so `femesh serve` is useful before the page exists.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "femesh/server/api.hpp"

namespace femesh {

// "text/html; charset=utf-8" for .html, "text/javascript" for .js/.mjs, and
// .css .json .svg .png .jpg .ico .wasm .map .txt .woff2; otherwise
// "application/octet-stream".
std::string mime_type_of(const std::filesystem::path& path);

// web_dir: canonical (canonical_directory), or none.
ApiResponse web_file_response(const std::optional<std::filesystem::path>& web_dir,
                              const std::string& request_path);

// The page served when the editor page is not built.
std::string builtin_index_page();

}  // namespace femesh
