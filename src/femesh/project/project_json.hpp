// The project file NAME.femesh.json: its parts (each a surface, scale, block
// structure, meshing options, edit history and element type) and its FE model
// definition, in a versioned schema (docs/project_file.md, docs/model.md).
//
// Version 2 holds "parts" and "model"; version 1 files (one surface, no model)
// still read, as one part named after the surface file (part_name_for_surface).
// ProjectFile is its first part (the one-part accessors surface, scale,
// history, meshing, blocks() that the one-part code uses) plus the others in
// more_parts; part(i) reaches any of them.
//
// read_project throws InputError whose where() is "FILE#/json/pointer" for a
// malformed or missing field, and names the version for an unknown
// "femesh_project_version". write_project writes atomically (a failed write
// leaves the old file untouched). The surface path is stored as given
// (resolving it, e.g. relative to the project file, is the caller's job);
// `meshing` is checked against the options table (meshing_option_table.hpp)
// and kept as written.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "femesh/blocks/history.hpp"
#include "femesh/model/fe_model.hpp"
#include "femesh/model/model_definition.hpp"

namespace femesh {

inline constexpr int kProjectVersion = 2;

// One surface (a bone, an implant) with its own block structure.
struct ProjectPart {
  std::string name = "part";           // a valid name (model_definition.hpp), unique in the project
  std::optional<std::string> surface;  // path of the bone surface; none: mesh blocks as they stand
  double scale = 1.0;                  // surface coordinates are multiplied by this (> 0)
  History history;                     // history.current() is the block structure
  nlohmann::json meshing = nlohmann::json::object();  // meshing options, passed through
  ElementType element_type = ElementType::C3D8;
  // CT materials of the part (image/ct_materials_json.hpp; its "image" relative
  // to the project file), checked when read; null: none.
  nlohmann::json materials = nullptr;

  const BlockStructure& blocks() const { return history.current(); }
  bool operator==(const ProjectPart&) const = default;
};

// The project: its first part (inherited: the one-part accessors) and the rest.
struct ProjectFile : ProjectPart {
  std::vector<ProjectPart> more_parts;  // parts 2, 3, ...
  ModelDefinition model;

  Index num_parts() const { return 1 + static_cast<Index>(more_parts.size()); }
  const ProjectPart& part(Index i) const { return i == 0 ? *this : more_parts.at(i - 1); }
  ProjectPart& part(Index i) { return i == 0 ? *this : more_parts.at(i - 1); }
  // The index of the part of that name, or -1.
  Index find_part(const std::string& name) const;
  std::vector<std::string> part_names() const;
  bool operator==(const ProjectFile&) const = default;
};

// A part name from a surface path: its stem with every character that is not
// a letter, digit or '_' replaced by '_', prefixed "p_" if it does not start
// with a letter, at most 40 characters ("phalanx_index_proximal").
std::string part_name_for_surface(const std::string& surface_path);

// Parses an element type name: "C3D8", "C3D8R", "C3D8I", "C3D20", "C3D20R"
// (element_type_name in model/check_fe_model.hpp is the inverse).
std::optional<ElementType> element_type_from_name(const std::string& name);

nlohmann::json to_json(const ProjectFile& p);
// `where` names the source in errors (a file path); "" for none.
ProjectFile project_from_json(const nlohmann::json& j, const std::string& where = "");

ProjectFile read_project(const std::filesystem::path& path);
void write_project(const std::filesystem::path& path, const ProjectFile& p);

}  // namespace femesh
