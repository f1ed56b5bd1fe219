// See project_json.hpp.
#include "femesh/io/project_json.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "femesh/blocks/blocks_json.hpp"
#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"

namespace femesh {

using nlohmann::json;

json to_json(const ProjectFile& p) {
  json j = json::object();
  j["femesh_project_version"] = kProjectVersion;
  j["surface"] = p.surface ? json(*p.surface) : json(nullptr);
  j["scale"] = p.scale;
  j["blocks"] = to_json(p.blocks());
  j["meshing"] = p.meshing;
  j["history"] = to_json(p.history);
  return j;
}

ProjectFile project_from_json(const json& j, const std::string& where) {
  auto fail = [&where](const std::string& pointer, const std::string& what) -> void {
    throw InputError(where + "#" + pointer, what);
  };
  try {
    if (!j.is_object()) fail("", "expected a JSON object (a femesh project)");
    const auto v = j.find("femesh_project_version");
    if (v == j.end())
      fail("/femesh_project_version", "is missing; this is not a femesh project file");
    if (!v->is_number_integer() || v->get<std::int64_t>() != kProjectVersion) {
      fail("/femesh_project_version", "unknown version " + v->dump() +
                                          "; this femesh reads version " +
                                          std::to_string(kProjectVersion));
    }
    ProjectFile p;
    if (const auto s = j.find("surface"); s != j.end() && !s->is_null()) {
      if (!s->is_string()) fail("/surface", "expected a path (a string) or null");
      p.surface = s->get<std::string>();
    }
    if (const auto s = j.find("scale"); s != j.end()) {
      if (!s->is_number() || !(s->get<double>() > 0) || !std::isfinite(s->get<double>())) {
        fail("/scale", "expected a positive number");
      }
      p.scale = s->get<double>();
    }
    if (const auto m = j.find("meshing"); m != j.end()) {
      if (!m->is_object()) fail("/meshing", "expected an object of meshing options");
      p.meshing = *m;
    }
    const auto b = j.find("blocks");
    if (b == j.end()) fail("/blocks", "is missing");
    BlockStructure blocks = block_structure_from_json(*b, "/blocks");
    if (const auto h = j.find("history"); h != j.end() && !h->is_null()) {
      p.history = history_from_json(*h, "/history");
      if (!(p.history.current() == blocks)) {
        fail("/blocks", "differs from the history's current state (#/history/states/" +
                            std::to_string(p.history.cursor()) + ")");
      }
    } else {
      p.history = History(std::move(blocks));
    }
    return p;
  } catch (const InputError& e) {
    // Pointers from the block parsers start with '#': prefix the source.
    if (!where.empty() && !e.where().empty() && e.where()[0] == '#') {
      throw InputError(where + e.where(), e.reason());
    }
    throw;
  }
}

ProjectFile read_project(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where, "cannot open the project file");
  std::stringstream text;
  text << in.rdbuf();
  json j;
  try {
    j = json::parse(text.str());
  } catch (const json::parse_error& e) {
    throw InputError(where, std::string("is not valid JSON: ") + e.what());
  }
  return project_from_json(j, where);
}

void write_project(const std::filesystem::path& path, const ProjectFile& p) {
  write_file_atomically(path, to_json(p).dump(1) + "\n");
}

}  // namespace femesh
