// See project_json.hpp.
#include "femesh/project/project_json.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "femesh/blocks/blocks_json.hpp"
#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/core/input_file.hpp"
#include "femesh/image/ct_materials_json.hpp"
#include "femesh/model/check_fe_model.hpp"
#include "femesh/model/check_model_definition.hpp"
#include "femesh/model/model_json.hpp"
#include "femesh/project/meshing_option_table.hpp"

namespace femesh {

using nlohmann::json;

namespace {

json part_json(const ProjectPart& p) {
  json j = json::object();
  j["name"] = p.name;
  j["surface"] = p.surface ? json(*p.surface) : json(nullptr);
  j["scale"] = p.scale;
  j["element_type"] = element_type_name(p.element_type);
  j["blocks"] = to_json(p.blocks());
  j["meshing"] = p.meshing;
  if (!p.materials.is_null()) j["materials"] = p.materials;
  j["history"] = to_json(p.history);
  return j;
}

// Reads a part's fields from `j` (a version 2 part, or a whole version 1
// file); `pointer` is j's JSON pointer. Pointers in errors are absolute.
ProjectPart part_from_json(const json& j, const std::string& pointer) {
  auto fail = [&pointer](const std::string& field, const std::string& what) -> void {
    throw InputError("#" + pointer + field, what);
  };
  if (!j.is_object()) fail("", "expected an object (a part)");
  ProjectPart p;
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
    // Checked now against the options table (errors name the pointer).
    MeshSurfaceOptions checked;
    apply_meshing_options(*m, checked, kMeshingScope, "#" + pointer + "/meshing");
    p.meshing = *m;
  }
  if (const auto m = j.find("materials"); m != j.end() && !m->is_null()) {
    // Checked now (errors name the pointer), applied when the project is built.
    (void)ct_material_settings_from_json(*m, "", pointer + "/materials");
    p.materials = *m;
  }
  if (const auto t = j.find("element_type"); t != j.end()) {
    const auto type = t->is_string() ? element_type_from_name(t->get<std::string>()) : std::nullopt;
    if (!type)
      fail("/element_type", "expected \"C3D8\", \"C3D8R\", \"C3D8I\", \"C3D20\" or \"C3D20R\"");
    p.element_type = *type;
  }
  const auto b = j.find("blocks");
  if (b == j.end()) fail("/blocks", "is missing");
  BlockStructure blocks = block_structure_from_json(*b, pointer + "/blocks");
  if (const auto h = j.find("history"); h != j.end() && !h->is_null()) {
    p.history = history_from_json(*h, pointer + "/history");
    if (!(p.history.current() == blocks)) {
      fail("/blocks", "differs from the history's current state (#" + pointer + "/history/states/" +
                          std::to_string(p.history.cursor()) + ")");
    }
  } else {
    p.history = History(std::move(blocks));
  }
  return p;
}

}  // namespace

Index ProjectFile::find_part(const std::string& name) const {
  for (Index i = 0; i < num_parts(); ++i)
    if (part(i).name == name) return i;
  return -1;
}

std::vector<std::string> ProjectFile::part_names() const {
  std::vector<std::string> names;
  for (Index i = 0; i < num_parts(); ++i) names.push_back(part(i).name);
  return names;
}

std::string part_name_for_surface(const std::string& surface_path) {
  std::string stem = std::filesystem::path(surface_path).stem().string();
  for (char& c : stem) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!ok) c = '_';
  }
  if (stem.empty() || !((stem[0] >= 'a' && stem[0] <= 'z') || (stem[0] >= 'A' && stem[0] <= 'Z')))
    stem = "p_" + stem;
  return stem.substr(0, 40);
}

std::optional<ElementType> element_type_from_name(const std::string& name) {
  for (ElementType t : {ElementType::C3D8, ElementType::C3D8R, ElementType::C3D8I,
                        ElementType::C3D20, ElementType::C3D20R}) {
    if (name == element_type_name(t)) return t;
  }
  return std::nullopt;
}

json to_json(const ProjectFile& p) {
  json j = json::object();
  j["femesh_project_version"] = kProjectVersion;
  j["parts"] = json::array();
  for (Index i = 0; i < p.num_parts(); ++i) j["parts"].push_back(part_json(p.part(i)));
  j["model"] = to_json(p.model);
  if (!p.notes.empty()) j["notes"] = p.notes;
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
    const std::int64_t version = v->is_number_integer() ? v->get<std::int64_t>() : -1;
    if (version != 1 && version != kProjectVersion) {
      fail("/femesh_project_version", "unknown version " + v->dump() +
                                          "; this femesh reads versions 1 and " +
                                          std::to_string(kProjectVersion));
    }
    ProjectFile p;
    if (version == 1) {  // one surface, no model: one part named after the surface
      static_cast<ProjectPart&>(p) = part_from_json(j, "");
      p.name = p.surface ? part_name_for_surface(*p.surface) : "part";
      return p;
    }
    for (const auto& [key, value] : j.items()) {
      if (key != "femesh_project_version" && key != "parts" && key != "model" && key != "notes")
        fail("/" + key, "unknown key; valid: femesh_project_version, parts, model, notes");
    }
    if (const auto n = j.find("notes"); n != j.end()) {
      if (!n->is_array()) fail("/notes", "expected an array of strings");
      for (size_t i = 0; i < n->size(); ++i) {
        if (!(*n)[i].is_string()) fail("/notes/" + std::to_string(i), "expected a string");
        p.notes.push_back((*n)[i].get<std::string>());
      }
    }
    const auto parts = j.find("parts");
    if (parts == j.end() || !parts->is_array() || parts->empty())
      fail("/parts", "expected an array of at least one part");
    for (size_t i = 0; i < parts->size(); ++i) {
      const std::string pointer = "/parts/" + std::to_string(i);
      if ((*parts)[i].is_object()) {
        for (const auto& [key, value] : (*parts)[i].items()) {
          const std::vector<std::string> valid = {"name",   "surface", "scale",     "element_type",
                                                  "blocks", "meshing", "materials", "history"};
          if (std::find(valid.begin(), valid.end(), key) == valid.end())
            fail(pointer + "/" + key,
                 "unknown key; valid: name, surface, scale, element_type, "
                 "blocks, meshing, materials, history");
        }
      }
      ProjectPart part = part_from_json((*parts)[i], pointer);
      const auto name = (*parts)[i].find("name");
      if (name == (*parts)[i].end() || !name->is_string() ||
          !is_valid_name(name->get<std::string>()))
        fail(pointer + "/name",
             "expected a name of letters, digits and '_' starting with a letter");
      part.name = name->get<std::string>();
      if (p.find_part(part.name) >= 0 && i > 0) fail(pointer + "/name", "duplicate part name");
      if (i == 0) {
        static_cast<ProjectPart&>(p) = std::move(part);
      } else {
        p.more_parts.push_back(std::move(part));
      }
    }
    if (const auto m = j.find("model"); m != j.end()) {
      p.model = model_definition_from_json(*m, where, "/model");
    }
    try {
      check_model_definition(p.model, p.part_names());
    } catch (const InputError& e) {
      throw InputError(where.empty() ? "model" : where + "#/model", e.what());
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
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) check_input_file(path);  // not a FIFO: it would block
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where, "cannot open the project file");
  std::stringstream text;
  text << in.rdbuf();
  // Nesting is bounded while parsing (the parser is iterative, but copying
  // and printing a JSON value recurse: a file of 10^5 "[" would overflow the
  // stack); no project nests more than a dozen levels.
  constexpr int kMaxDepth = 64;
  json j;
  try {
    j = json::parse(text.str(), [&](int depth, json::parse_event_t, json&) {
      if (depth > kMaxDepth) {
        throw InputError(where, "nested deeper than " + std::to_string(kMaxDepth) + " levels");
      }
      return true;
    });
  } catch (const json::exception& e) {  // parse_error; out_of_range for 1e999
    throw InputError(where, std::string("is not valid JSON: ") + e.what());
  }
  return project_from_json(j, where);
}

void write_project(const std::filesystem::path& path, const ProjectFile& p) {
  write_file_atomically(path, to_json(p).dump(1) + "\n");
}

}  // namespace femesh
