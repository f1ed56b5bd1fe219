// See api.hpp.
#include "femesh/server/api.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <initializer_list>
#include <new>
#include <optional>
#include <string_view>
#include <system_error>

#include "femesh/blocks/blocks_json.hpp"
#include "femesh/core/error.hpp"
#include "femesh/mesh/result_json.hpp"
#include "femesh/model/model_json.hpp"
#include "femesh/project/project_description.hpp"
#include "femesh/server/evaluated_sets.hpp"
#include "femesh/server/quality_arrays.hpp"
#include "femesh/server/safe_path.hpp"

namespace femesh {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// ---- request pieces --------------------------------------------------------

// Refuses query parameters other than `valid`.
void check_query(const ApiRequest& r, std::initializer_list<std::string_view> valid) {
  for (const auto& [key, value] : r.query) {
    if (std::find(valid.begin(), valid.end(), key) == valid.end()) {
      throw InputError(
          key, valid.size() == 0
                   ? std::string("unknown query parameter; this endpoint takes none")
                   : fmt::format("unknown query parameter; valid: {}", fmt::join(valid, ", ")));
    }
  }
}

std::string query_string(const ApiRequest& r, const std::string& key,
                         const std::string& fallback = {}) {
  const auto it = r.query.find(key);
  return it == r.query.end() ? fallback : it->second;
}

bool query_bool(const ApiRequest& r, const std::string& key) {
  const std::string v = query_string(r, key, "0");
  if (v == "1" || v == "true") return true;
  if (v == "0" || v == "false") return false;
  throw InputError(key, "expected 0 or 1 (or false, true), not \"" + v + "\"");
}

// Refuses body keys other than `valid`.
void check_keys(const json& body, std::initializer_list<std::string_view> valid) {
  for (const auto& [key, value] : body.items()) {
    if (std::find(valid.begin(), valid.end(), key) == valid.end()) {
      throw InputError("body#/" + key,
                       valid.size() == 0
                           ? std::string("unknown key; this endpoint takes none")
                           : fmt::format("unknown key; valid: {}", fmt::join(valid, ", ")));
    }
  }
}

std::string body_string(const json& body, const std::string& key, bool required = false) {
  const auto it = body.find(key);
  if (it == body.end() || it->is_null()) {
    if (required) throw InputError("body#/" + key, "missing; expected a string");
    return {};
  }
  if (!it->is_string()) throw InputError("body#/" + key, "expected a string");
  return it->get<std::string>();
}

bool body_bool(const json& body, const std::string& key) {
  const auto it = body.find(key);
  if (it == body.end() || it->is_null()) return false;
  if (!it->is_boolean()) throw InputError("body#/" + key, "expected true or false");
  return it->get<bool>();
}

// ---- responses -------------------------------------------------------------

ApiResponse json_response(const json& j, int status = 200) {
  ApiResponse r;
  r.status = status;
  // A message may quote a client's bytes that are not UTF-8 (a path, a query
  // value): they are replaced (U+FFFD) rather than failing the reply.
  r.body = j.dump(-1, ' ', false, json::error_handler_t::replace);
  return r;
}

ApiResponse binary_response(std::string bytes) {
  ApiResponse r;
  r.content_type = "application/octet-stream";
  r.body = std::move(bytes);
  return r;
}

json change_json(const SessionChange& c) {
  return {{"action", c.action},
          {"part", c.part},
          {"revision", c.revision},
          {"merged", c.merged},
          {"cursor", c.cursor},
          {"num_states", c.num_states},
          {"can_undo", c.can_undo},
          {"can_redo", c.can_redo},
          {"valid", is_valid(c.diagnostics)},
          {"diagnostics", to_json(c.diagnostics)},
          {"blocks", describe_block_structure(c.blocks)}};
}

json phases_json(const std::vector<PhaseTime>& phases) {
  json j = json::object();
  for (const PhaseTime& p : phases) j[p.name] = j.value(p.name, 0.0) + p.seconds;
  return j;
}

json build_json(const BuildOutcome& o) {
  const SessionBuild& b = *o.build;
  const ProjectBuildResult& r = b.result;
  json mesh = mesh_counts_json(r.mesh);
  mesh["boundary_quads"] = b.boundary.quads.size();
  mesh["exterior_block_faces"] = r.exterior_faces.size();
  mesh["buffer_bytes"] = b.mesh_buffer.size();
  json j = {{"part", b.part},
            {"draft", b.draft},
            {"cached", o.cached},
            {"revision", b.revision},
            {"seconds", b.seconds},
            {"phases", phases_json(b.phases)},
            {"mesh", mesh},
            {"smoothing", smoothing_json(r)},
            {"untangle", to_json(r.untangle)},
            {"optimize", to_json(r.optimize)},
            {"quality", to_json(r.summary)},
            {"warnings", r.warnings}};
  if (r.diagnosis) j["surface"] = {{"triangles", r.diagnosis->num_triangles}};
  return j;
}

// X-Femesh-Cached says whether this request found the build made: the page
// asks for POST /api/build and GET /api/mesh side by side, and either may be
// the one that builds (one build at a time; the other finds it cached).
void add_build_headers(ApiResponse& r, const BuildOutcome& o) {
  r.headers.emplace_back("X-Femesh-Revision", std::to_string(o.build->revision));
  r.headers.emplace_back("X-Femesh-Draft", o.build->draft ? "1" : "0");
  r.headers.emplace_back("X-Femesh-Cached", o.cached ? "1" : "0");
}

// ---- endpoints ---------------------------------------------------------------

ApiResponse get_project(EditorSession& s, const ApiRequest& r, const json&) {
  check_query(r, {});
  json j;
  s.inspect([&](const ProjectFile& p, const fs::path& path, std::uint64_t revision) {
    json project = to_json(p);
    for (json& part : project["parts"]) part.erase("history");  // GET /api/history has it
    j = {{"revision", revision},
         {"file", relative_to_root(s.root(), path)},
         {"root", s.root().string()},
         {"project", std::move(project)},
         {"description", describe_project(p)}};
  });
  return json_response(j);
}

ApiResponse post_load(EditorSession& s, const ApiRequest&, const json& body) {
  check_keys(body, {"path"});
  json j = change_json(s.load(body_string(body, "path", true)));
  j["file"] = relative_to_root(s.root(), s.project_path());
  return json_response(j);
}

ApiResponse post_edit(EditorSession& s, const ApiRequest&, const json& body) {
  // The edit's own fields go to edit_from_json, which refuses unknown ones.
  json edit = body;
  const std::string gesture = body_string(body, "gesture");
  const std::string part = body_string(body, "part");
  edit.erase("gesture");
  edit.erase("part");
  return json_response(change_json(s.apply(edit, gesture, part)));
}

ApiResponse post_undo(EditorSession& s, const ApiRequest&, const json& body) {
  check_keys(body, {"part"});
  return json_response(change_json(s.undo(body_string(body, "part"))));
}

ApiResponse post_redo(EditorSession& s, const ApiRequest&, const json& body) {
  check_keys(body, {"part"});
  return json_response(change_json(s.redo(body_string(body, "part"))));
}

// The index of the part named `name` ("" = the first); InputError("part") listing them.
Index part_named(const ProjectFile& p, const std::string& name) {
  const Index i = name.empty() ? 0 : p.find_part(name);
  if (i < 0) {
    throw InputError(
        "part", fmt::format("no part \"{}\"; parts: {}", name, fmt::join(p.part_names(), ", ")));
  }
  return i;
}

// A GET of one part's state (query: part): `describe` gives the reply from
// the part, its index and the project's revision, under the session's lock.
template <class Describe>
ApiResponse get_part(EditorSession& s, const ApiRequest& r, Describe describe) {
  check_query(r, {"part"});
  const std::string name = query_string(r, "part");
  json j;
  s.inspect([&](const ProjectFile& p, const fs::path&, std::uint64_t revision) {
    j = describe(p, part_named(p, name), revision);
  });
  return json_response(j);
}

ApiResponse get_history(EditorSession& s, const ApiRequest& r, const json&) {
  return get_part(s, r, [](const ProjectFile& p, Index i, std::uint64_t revision) {
    const History& h = p.part(i).history;
    return json{{"part", p.part(i).name},      {"revision", revision},
                {"cursor", h.cursor()},        {"num_states", h.states().size()},
                {"can_undo", h.can_undo()},    {"can_redo", h.can_redo()},
                {"steps", to_json(h)["steps"]}};
  });
}

ApiResponse get_blocks(EditorSession& s, const ApiRequest& r, const json&) {
  return get_part(s, r, [](const ProjectFile& p, Index i, std::uint64_t revision) {
    const BlockStructure& blocks = p.part(i).blocks();
    const std::vector<Diagnostic> diagnostics = check_block_structure(blocks);
    return json{{"part", p.part(i).name},
                {"revision", revision},
                {"parts", p.part_names()},
                {"valid", is_valid(diagnostics)},
                {"diagnostics", to_json(diagnostics)},
                {"blocks", describe_block_structure(blocks)}};
  });
}

ApiResponse get_model(EditorSession& s, const ApiRequest& r, const json&) {
  check_query(r, {});
  json j;
  s.inspect([&](const ProjectFile& p, const fs::path&, std::uint64_t revision) {
    j = {{"revision", revision}, {"model", to_json(p.model)}, {"parts", p.part_names()}};
  });
  return json_response(j);
}

ApiResponse put_model(EditorSession& s, const ApiRequest& r, const json& body) {
  // An empty body would silently clear the definition: "{}" says so on purpose.
  if (r.body.empty())
    throw InputError("body", "missing; expected the model definition ({} clears it)");
  return json_response(change_json(s.set_model(body)));
}

ApiResponse post_build(EditorSession& s, const ApiRequest&, const json& body) {
  check_keys(body, {"part", "draft"});
  return json_response(
      build_json(s.build({.part = body_string(body, "part"), .draft = body_bool(body, "draft")})));
}

// `revision=N`: the build made at revision N, from the cache only (409 when
// it is gone): the page asks so for the values of the mesh it draws.
std::optional<std::uint64_t> query_revision(const ApiRequest& r) {
  const auto it = r.query.find("revision");
  if (it == r.query.end()) return std::nullopt;
  const std::string& v = it->second;
  std::uint64_t n = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  if (v.empty() || ec != std::errc{} || end != v.data() + v.size()) {
    throw InputError("revision", "expected a revision number (0, 1, ...), not \"" + v + "\"");
  }
  return n;
}

BuildOutcome build_of_query(EditorSession& s, const ApiRequest& r) {
  const BuildRequest request{.part = query_string(r, "part"), .draft = query_bool(r, "draft")};
  const std::optional<std::uint64_t> revision = query_revision(r);
  return revision ? s.cached_build(request, *revision) : s.build(request);
}

ApiResponse get_mesh(EditorSession& s, const ApiRequest& r, const json&) {
  check_query(r, {"part", "draft", "revision"});
  const BuildOutcome o = build_of_query(s, r);
  ApiResponse out = binary_response(o.build->mesh_buffer);
  add_build_headers(out, o);
  return out;
}

// The per-hex arrays of CT materials, after the quality metrics in the list.
constexpr std::array<std::string_view, 3> kCtArrays = {"modulus", "density", "hu"};

const std::vector<double>& ct_array(const ElementCtValues& v, const std::string& name) {
  return name == "modulus" ? v.modulus : name == "density" ? v.density : v.hu;
}

ApiResponse get_quality(EditorSession& s, const ApiRequest& r, const json&) {
  check_query(r, {"metric", "part", "draft", "revision"});
  const std::string metric = query_string(r, "metric", "scaled_jacobian");
  const auto ct_at = std::find(kCtArrays.begin(), kCtArrays.end(), metric);
  if (ct_at == kCtArrays.end()) {
    quality_array(HexQuality{}, metric);  // an unknown name fails before any build
  } else if (s.materials(query_string(r, "part")).second.is_null()) {
    throw InputError(
        "metric",
        "\"" + metric + "\": the part has no CT materials (PUT /api/materials sets them)");
  }
  const BuildOutcome o = build_of_query(s, r);
  ApiResponse out;
  if (ct_at == kCtArrays.end()) {
    const QualityArray a = quality_array(o.build->result.quality, metric);
    out = binary_response(encode_quality_buffer(*a.values, a.index));
  } else {
    const std::shared_ptr<const SessionCt> ct = s.ct_materials(o.build);
    if (!ct) throw InputError("metric", "\"" + metric + "\": the part has no CT materials");
    const auto index = quality_array_names().size() + (ct_at - kCtArrays.begin());
    out = binary_response(encode_quality_buffer(ct_array(ct->result.values, metric),
                                                static_cast<std::uint32_t>(index)));
  }
  add_build_headers(out, o);
  return out;
}

ApiResponse get_quality_summary(EditorSession& s, const ApiRequest& r, const json&) {
  check_query(r, {"part", "draft", "revision"});
  const BuildOutcome o = build_of_query(s, r);
  json metrics = quality_array_names();
  if (!s.materials(o.build->part).second.is_null()) {
    for (std::string_view name : kCtArrays) metrics.push_back(name);
  }
  return json_response({{"part", o.build->part},
                        {"draft", o.build->draft},
                        {"revision", o.build->revision},
                        {"quality", to_json(o.build->result.summary)},
                        {"metrics", std::move(metrics)}});
}

ApiResponse get_sets(EditorSession& s, const ApiRequest& r, const json&) {
  check_query(r, {"part", "draft", "revision"});
  const BuildOutcome o = build_of_query(s, r);
  json j;
  s.inspect([&](const ProjectFile& p, const fs::path&, std::uint64_t) {
    const Index i = p.find_part(o.build->part);
    if (i < 0) throw InputError("part", "\"" + o.build->part + "\": no such part now");
    j = evaluated_sets_json(p, i, o.build->result);
  });
  j["part"] = o.build->part;
  j["draft"] = o.build->draft;
  j["revision"] = o.build->revision;
  return json_response(j);
}

ApiResponse get_materials(EditorSession& s, const ApiRequest& r, const json&) {
  check_query(r, {"part"});
  const auto [part, materials] = s.materials(query_string(r, "part"));
  return json_response({{"part", part}, {"materials", materials}});
}

ApiResponse put_materials(EditorSession& s, const ApiRequest&, const json& body) {
  check_keys(body, {"part", "materials"});
  if (!body.contains("materials")) {
    throw InputError("body#/materials", "missing; expected the settings (or null to clear them)");
  }
  const auto [change, ct] = s.set_materials(body["materials"], body_string(body, "part"));
  json j = change_json(change);
  j["summary"] = ct ? to_json(ct->result, ct->settings) : json(nullptr);
  return json_response(j);
}

ApiResponse get_build_status(EditorSession& s, const ApiRequest& r, const json&) {
  check_query(r, {});
  const BuildStatus b = s.build_status();
  return json_response({{"running", b.running},
                        {"part", b.part},
                        {"draft", b.draft},
                        {"phase", b.phases.empty() ? std::string() : b.phases.back()},
                        {"phases", b.phases},
                        {"elapsed", b.elapsed},
                        {"revision", b.revision}});
}

ApiResponse get_surface(EditorSession& s, const ApiRequest& r, const json&) {
  check_query(r, {"part"});
  const std::shared_ptr<const ProjectSurface> surface = s.surface(query_string(r, "part"));
  if (!surface)
    return error_response(404, "surface: the part has none (its blocks are meshed as they stand)");
  return binary_response(encode_surface_buffer(surface->surface));
}

ApiResponse post_save(EditorSession& s, const ApiRequest&, const json& body) {
  check_keys(body, {"path"});
  const fs::path path = s.save_copy(body_string(body, "path", true));
  return json_response({{"saved", relative_to_root(s.root(), path)}});
}

ApiResponse get_export(EditorSession& s, const ApiRequest& r, const json&) {
  check_query(r, {"format"});
  const ExportFormat f = export_format_from_name(query_string(r, "format", "inp"));
  ApiResponse out;
  out.content_type = export_content_type(f);
  ExportBuild how;
  out.body = s.export_bytes(f, &how);
  const std::string stem = s.project_path().stem().stem().string();
  out.headers.emplace_back("Content-Disposition",
                           "attachment; filename=\"" + stem + "." + export_format_name(f) + "\"");
  // Whether the export rebuilt the mesh ("built"), found it current
  // ("current") or needed none ("none"), for the page's status line.
  out.headers.emplace_back("X-Femesh-Export-Build", !how.needed  ? "none"
                                                    : how.cached ? "current"
                                                                 : "built");
  out.headers.emplace_back("X-Femesh-Build-Seconds", std::to_string(how.seconds));
  return out;
}

ApiResponse post_export(EditorSession& s, const ApiRequest&, const json& body) {
  check_keys(body, {"path"});
  ExportBuild how;
  const fs::path path = s.export_to(body_string(body, "path", true), &how);
  return json_response({{"exported", relative_to_root(s.root(), path)},
                        {"build", !how.needed  ? "none"
                                  : how.cached ? "current"
                                               : "built"},
                        {"build_seconds", how.seconds}});
}

using Handler = ApiResponse (*)(EditorSession&, const ApiRequest&, const json&);

struct Route {
  std::string_view path;
  std::string_view method;
  Handler handler;
  std::string_view summary;
};

ApiResponse get_index(EditorSession&, const ApiRequest&, const json&);

constexpr std::array kRoutes = {
    Route{"/api", "GET", get_index, "this list"},
    Route{"/api/project", "GET", get_project, "project JSON, description, diagnostics"},
    Route{"/api/load", "POST", post_load, "{path}: open another project under the root"},
    Route{"/api/edit", "POST", post_edit, "an edit (docs/project_file.md) + gesture, part"},
    Route{"/api/undo", "POST", post_undo, "{part}: undo the last step"},
    Route{"/api/redo", "POST", post_redo, "{part}: redo the next step"},
    Route{"/api/history", "GET", get_history, "?part=: cursor, states, steps"},
    Route{"/api/blocks", "GET", get_blocks, "?part=: a part's block structure, described"},
    Route{"/api/model", "GET", get_model, "the model definition"},
    Route{"/api/model", "PUT", put_model, "replace the model definition (docs/model.md)"},
    Route{"/api/build", "POST", post_build, "{part, draft}: mesh; counts, quality, timings"},
    Route{"/api/build/status", "GET", get_build_status, "the build running now, its phase"},
    Route{"/api/mesh", "GET", get_mesh, "?part=&draft=: binary mesh (FMSH)"},
    Route{"/api/quality", "GET", get_quality, "?metric=&part=&draft=: binary Float32 per hex"},
    Route{"/api/quality/summary", "GET", get_quality_summary, "?part=&draft=: quality JSON"},
    Route{"/api/surface", "GET", get_surface, "?part=: binary surface (FSRF)"},
    Route{"/api/sets", "GET", get_sets, "?part=&draft=: the model's sets on the mesh"},
    Route{"/api/materials", "GET", get_materials, "?part=: the part's CT-material settings"},
    Route{"/api/materials", "PUT", put_materials, "{part, materials}: set (null: clear) them"},
    Route{"/api/save", "POST", post_save, "{path}: write a copy under the root"},
    Route{"/api/export", "GET", get_export, "?format=inp|vtu|feb|msh: the file"},
    Route{"/api/export", "POST", post_export, "{path}: write the file under the root"},
};

ApiResponse get_index(EditorSession&, const ApiRequest& r, const json&) {
  check_query(r, {});
  json list = json::array();
  for (const Route& route : kRoutes) {
    list.push_back({{"method", route.method}, {"path", route.path}, {"summary", route.summary}});
  }
  return json_response({{"endpoints", list}, {"docs", "docs/server.md"}});
}

// "application/json", "application/json; charset=utf-8", any case.
bool is_json_content_type(const std::string& content_type) {
  std::string t = content_type.substr(0, content_type.find(';'));
  t.erase(std::remove_if(t.begin(), t.end(), [](unsigned char c) { return std::isspace(c); }),
          t.end());
  std::transform(t.begin(), t.end(), t.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return t == "application/json";
}

// Refuses a string (value or key) longer than kMaxStringBytes anywhere in the
// body: no field of the API needs more (a path is at most PATH_MAX), and an
// unbounded one (a 15 MiB "gesture") would be saved and rewritten forever.
// Also refuses nesting deeper than kMaxJsonDepth (no body of the API nests
// more than a few levels; a 16 MiB "[[[[..." would exhaust the stack of any
// recursive walk over it).
constexpr int kMaxJsonDepth = 64;

void check_string_lengths(const json& j, const std::string& where, int depth = 0) {
  if (depth > kMaxJsonDepth) {
    throw InputError(where, fmt::format("nested deeper than {} levels", kMaxJsonDepth));
  }
  auto too_long = [](const std::string& s) { return s.size() > kMaxStringBytes; };
  if (j.is_string()) {
    if (too_long(j.get_ref<const std::string&>())) {
      throw InputError(where, fmt::format("a string of {} bytes, over the limit of {}",
                                          j.get_ref<const std::string&>().size(), kMaxStringBytes));
    }
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (too_long(key)) {
        throw InputError(where, fmt::format("a key of {} bytes, over the limit of {}", key.size(),
                                            kMaxStringBytes));
      }
      check_string_lengths(value, where + "/" + key, depth + 1);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      check_string_lengths(j[i], where + "/" + std::to_string(i), depth + 1);
    }
  }
}

json parse_body(const ApiRequest& r) {
  if (r.body.empty()) return json::object();
  json j;
  try {
    j = json::parse(r.body, [](int depth, json::parse_event_t, json&) {
      if (depth > kMaxJsonDepth) {
        throw InputError("body", fmt::format("nested deeper than {} levels", kMaxJsonDepth));
      }
      return true;
    });
  } catch (const json::exception& e) {  // parse_error; out_of_range for 1e999
    throw InputError("body", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError("body", "expected a JSON object");
  check_string_lengths(j, "body#");
  return j;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string percent_decode(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && i + 2 < s.size() && hex_digit(s[i + 1]) >= 0 &&
               hex_digit(s[i + 2]) >= 0) {
      out += static_cast<char>(hex_digit(s[i + 1]) * 16 + hex_digit(s[i + 2]));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace

ApiResponse error_response(int status, const std::string& message) {
  return json_response({{"error", message}}, status);
}

ApiRequest make_api_request(std::string method, const std::string& target, std::string body,
                            std::string content_type) {
  ApiRequest r;
  r.method = std::move(method);
  r.body = std::move(body);
  r.content_type = std::move(content_type);
  const std::size_t q = target.find('?');
  r.path = percent_decode(std::string_view(target).substr(0, q));
  if (q == std::string::npos) return r;
  std::string_view rest = std::string_view(target).substr(q + 1);
  while (!rest.empty()) {
    const std::size_t amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    const std::size_t eq = pair.find('=');
    if (!pair.empty()) {
      r.query.emplace(percent_decode(pair.substr(0, eq)),
                      eq == std::string_view::npos ? "" : percent_decode(pair.substr(eq + 1)));
    }
    if (amp == std::string_view::npos) break;
    rest = rest.substr(amp + 1);
  }
  return r;
}

ApiResponse handle_api(EditorSession& session, const ApiRequest& request, const ApiLimits& limits) {
  std::string path = request.path;
  while (path.size() > 1 && path.back() == '/') path.pop_back();  // "/api/mesh/" = "/api/mesh"
  const Route* route = nullptr;
  std::vector<std::string_view> allowed;
  for (const Route& r : kRoutes) {
    if (r.path != path) continue;
    allowed.push_back(r.method);
    if (r.method == request.method) route = &r;
  }
  if (allowed.empty()) {
    return error_response(404, request.path + ": no such endpoint (GET /api lists them)");
  }
  if (route == nullptr) {
    ApiResponse r =
        error_response(405, fmt::format("{}: method {} not allowed; allowed: {}", request.path,
                                        request.method, fmt::join(allowed, ", ")));
    r.headers.emplace_back("Allow", fmt::format("{}", fmt::join(allowed, ", ")));
    return r;
  }
  if (request.body.size() > limits.max_body_bytes) {
    return error_response(413, fmt::format("body: {} bytes, over the limit of {} bytes",
                                           request.body.size(), limits.max_body_bytes));
  }
  const bool takes_body = route->method == "POST" || route->method == "PUT";
  if (takes_body && !is_json_content_type(request.content_type)) {
    return error_response(
        415, "Content-Type: \"" + request.content_type + "\"; expected application/json");
  }
  try {
    for (const auto& [key, value] : request.query) {
      if (key.size() > kMaxStringBytes || value.size() > kMaxStringBytes) {
        throw InputError("query",
                         fmt::format("a parameter over the limit of {} bytes", kMaxStringBytes));
      }
    }
    const json body = takes_body ? parse_body(request) : json::object();
    if (!takes_body && !request.body.empty()) {
      throw InputError("body", request.method + " takes no body");
    }
    return route->handler(session, request, body);
  } catch (const StaleBuild& e) {
    return error_response(409, e.what());
  } catch (const InputError& e) {
    return error_response(400, e.what());
  } catch (const json::exception& e) {
    // A body field of the wrong JSON type or range where a reader asked for
    // another (a string for a number, 1e300 for an int): the client's error.
    return error_response(400, std::string("body: ") + e.what());
  } catch (const std::bad_alloc&) {
    return error_response(500, "internal error: out of memory");
  } catch (const std::exception& e) {
    return error_response(500, std::string("internal error: ") + e.what());
  }
}

}  // namespace femesh
